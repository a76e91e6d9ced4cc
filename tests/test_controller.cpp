// The architecture controllers: epsilon_k schedule, C_best as a top-k
// buffer, softmax statistics, uniform draws, the three score rules.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "nasdqn/controller.h"

using namespace nasdqn;

namespace {
Controller learned(std::uint16_t space = 27, ControllerConfig c = ControllerConfig{}) {
  Controller ctl;
  REQUIRE(controller_init(&ctl, ControllerKind::kLearned, c, space, 0).ok());
  return ctl;
}
}  // namespace

TEST_CASE("epsilon_k: eps_0, times rho per update, floored at eps_min") {
  Controller ctl = learned();
  CHECK(ctl.epsilon == 1.0f);
  float expected = 1.0f;
  for (int k = 0; k < 60; ++k) {
    controller_update_score(ctl, static_cast<std::uint16_t>(k % 27), static_cast<float>(k));
    const float next = expected * 0.95f;
    expected = next > 0.1f ? next : 0.1f;
    CHECK(ctl.epsilon == expected);
  }
  CHECK(ctl.epsilon == 0.1f);
}

TEST_CASE("C_best keeps the top k, best first; the lowest is evicted; ties go to the lower index") {
  ControllerConfig c;
  c.top_k = 3;
  Controller ctl = learned(27, c);
  controller_update_score(ctl, 4, 10.0f);
  controller_update_score(ctl, 9, 30.0f);
  controller_update_score(ctl, 2, 20.0f);
  REQUIRE(ctl.best_count == 3u);
  CHECK(ctl.best_index[0] == 9);
  CHECK(ctl.best_index[1] == 2);
  CHECK(ctl.best_index[2] == 4);
  controller_update_score(ctl, 7, 25.0f);  // evicts 4 (score 10)
  CHECK(ctl.best_index[0] == 9);
  CHECK(ctl.best_index[1] == 7);
  CHECK(ctl.best_index[2] == 2);
  controller_update_score(ctl, 5, 5.0f);  // below all: not admitted
  CHECK(ctl.best_index[2] == 2);
  controller_update_score(ctl, 1, 25.0f);  // ties with 7: lower index first
  CHECK(ctl.best_index[1] == 1);
  CHECK(ctl.best_index[2] == 7);
  CHECK(ctl.best_score[0] == 30.0f);
}

TEST_CASE("score rules: latest, mean, best for a configuration evaluated twice") {
  for (ScoreRule rule : {ScoreRule::kLatest, ScoreRule::kMean, ScoreRule::kBest}) {
    ControllerConfig c;
    c.score_rule = rule;
    Controller ctl = learned(27, c);
    controller_update_score(ctl, 3, 100.0f);
    controller_update_score(ctl, 3, 50.0f);
    const float expected = rule == ScoreRule::kLatest ? 50.0f : rule == ScoreRule::kMean ? 75.0f : 100.0f;
    CHECK(controller_rule_score(ctl, 3) == expected);
    REQUIRE(ctl.best_count == 1u);  // one entry per configuration, never duplicated
    CHECK(ctl.best_score[0] == expected);
  }
}

TEST_CASE("with C_best empty the draw is uniform over the space, whatever epsilon") {
  ControllerConfig c;
  c.epsilon_start = 0.0f;
  c.epsilon_min = 0.0f;
  Controller ctl = learned(9, c);
  Rng rng = rng_from_seed(12);
  int counts[9] = {};
  for (int k = 0; k < 45000; ++k) {
    SampleTrace tr;
    counts[controller_sample(ctl, rng, &tr)] += 1;
    REQUIRE(tr.explored);
  }
  for (int n : counts) CHECK(n == doctest::Approx(5000).epsilon(0.06));
}

TEST_CASE("with epsilon_k = 0 the selection frequencies match the softmax of z-scores") {
  ControllerConfig c;
  c.epsilon_start = 0.0f;
  c.epsilon_min = 0.0f;
  Controller ctl = learned(27, c);
  const float scores[] = {120.0f, 150.0f, 90.0f, 180.0f, 60.0f};
  const std::uint16_t configs[] = {3, 8, 11, 20, 26};
  for (int k = 0; k < 5; ++k) controller_update_score(ctl, configs[k], scores[k]);

  // Expected probabilities, computed here in double from the paper's formulas.
  double mean = 0, var = 0;
  for (float s : scores) mean += s / 5.0;
  for (float s : scores) var += (s - mean) * (s - mean) / 5.0;
  const double sd = std::sqrt(var);
  double z[5], w[5], wsum = 0;
  for (int k = 0; k < 5; ++k) {
    z[k] = (scores[k] - mean) / (sd + 1e-8);
    w[k] = std::exp(z[k] / 1.5);
    wsum += w[k];
  }
  Rng rng = rng_from_seed(77);
  const int draws = 200000;
  std::vector<int> counts(27, 0);
  SampleTrace tr;
  for (int k = 0; k < draws; ++k) {
    counts[controller_sample(ctl, rng, &tr)] += 1;
    REQUIRE(!tr.explored);
  }
  // The trace reports the same z and P.
  for (std::uint32_t b = 0; b < tr.best_count; ++b) {
    int src = 0;
    while (configs[src] != tr.best_index[b]) ++src;
    CHECK(tr.best_z[b] == doctest::Approx(z[src]).epsilon(1e-5));
    CHECK(tr.best_prob[b] == doctest::Approx(w[src] / wsum).epsilon(1e-5));
  }
  // Tolerance: 5 binomial standard deviations of each frequency.
  for (int k = 0; k < 5; ++k) {
    const double p = w[k] / wsum;
    const double freq = static_cast<double>(counts[configs[k]]) / draws;
    const double sigma = std::sqrt(p * (1 - p) / draws);
    CAPTURE(k);
    CHECK(std::fabs(freq - p) < 5 * sigma);
  }
  int outside = 0;
  for (int i = 0; i < 27; ++i) {
    bool in = false;
    for (std::uint16_t cfg : configs) in = in || cfg == i;
    if (!in) outside += counts[static_cast<std::size_t>(i)];
  }
  CHECK(outside == 0);
}

TEST_CASE("exploration happens with probability epsilon_k") {
  ControllerConfig c;
  c.epsilon_start = 0.3f;
  c.epsilon_decay = 1.0f;
  c.epsilon_min = 0.3f;
  Controller ctl = learned(27, c);
  controller_update_score(ctl, 0, 1.0f);
  Rng rng = rng_from_seed(4);
  int explored = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    SampleTrace tr;
    (void)controller_sample(ctl, rng, &tr);
    explored += tr.explored ? 1 : 0;
    CHECK(tr.epsilon == 0.3f);
  }
  CHECK(static_cast<double>(explored) / n == doctest::Approx(0.3).epsilon(0.03));
}

TEST_CASE("Random-NAS is uniform over the whole space; Fixed always returns its index") {
  Controller rnd;
  REQUIRE(controller_init(&rnd, ControllerKind::kRandom, ControllerConfig{}, 27, 0).ok());
  Rng rng = rng_from_seed(6);
  std::vector<int> counts(27, 0);
  for (int k = 0; k < 54000; ++k) counts[controller_sample(rnd, rng, nullptr)] += 1;
  for (int n : counts) CHECK(n == doctest::Approx(2000).epsilon(0.1));

  Controller fixed;
  REQUIRE(controller_init(&fixed, ControllerKind::kFixed, ControllerConfig{}, 1, 0).ok());
  for (int k = 0; k < 10; ++k) CHECK(controller_sample(fixed, rng, nullptr) == 0);
}

TEST_CASE("controller config errors") {
  Controller ctl;
  ControllerConfig c;
  c.top_k = 0;
  CHECK(controller_init(&ctl, ControllerKind::kLearned, c, 27, 0).code == StatusCode::kInvalidArgument);
  c = ControllerConfig{};
  c.temperature = -1.0f;
  CHECK(!controller_init(&ctl, ControllerKind::kLearned, c, 27, 0).ok());
  c = ControllerConfig{};
  c.zscore_epsilon = NAN;
  CHECK(controller_init(&ctl, ControllerKind::kLearned, c, 27, 0).code == StatusCode::kNonFinite);
  CHECK(!controller_init(&ctl, ControllerKind::kLearned, ControllerConfig{}, 0, 0).ok());
  CHECK(!controller_init(&ctl, ControllerKind::kFixed, ControllerConfig{}, 3, 5).ok());
}

TEST_CASE("a non-finite score never enters C_best") {
  Controller ctl = learned();
  controller_update_score(ctl, 2, NAN);
  CHECK(ctl.best_count == 0u);
  controller_update_score(ctl, 5, 12.0f);
  controller_update_score(ctl, 7, NAN);
  REQUIRE(ctl.best_count == 1u);
  CHECK(ctl.best_index[0] == 5);
  CHECK(ctl.score_updates == 3u);
}

TEST_CASE("the trace shows the softmax over C_best even when the draw explores") {
  Controller ctl = learned();  // eps 1 -> 0.95 after one update: almost surely explores
  controller_update_score(ctl, 4, 10.0f);
  controller_update_score(ctl, 9, 20.0f);
  Rng rng = rng_from_seed(3);
  SampleTrace tr;
  (void)controller_sample(ctl, rng, &tr);
  REQUIRE(tr.best_count == 2u);
  CHECK(tr.best_prob[0] + tr.best_prob[1] == doctest::Approx(1.0f));
  CHECK(tr.best_prob[0] > tr.best_prob[1]);  // config 9 (score 20) is first and likelier
}
