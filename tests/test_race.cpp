// The race agent (nasdqn/race.h): candidates that learn on one minibatch
// per step, a K = 0 race that is the fixed agent bit for bit, promotions
// that keep the promoted network's weights, deployment of the best score,
// nominees that never duplicate a racing configuration, its checkpoint,
// its footprint, and every bad value refused at init.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/hash.h"
#include "nasdqn/policy.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {

constexpr std::uint32_t kRaceGolden = 7;
constexpr std::uint32_t kRandomRaceGolden = 8;
constexpr std::uint32_t kSmallGolden = 2;

std::vector<float> copy_of(const float* p, std::size_t n) { return std::vector<float>(p, p + n); }

bool same_bits(const float* a, const std::vector<float>& b) {
  return std::memcmp(a, b.data(), b.size() * sizeof(float)) == 0;
}

// Every record, and each slot's weights when an update begins (before the
// evaluation may promote and the nominations restart slots).
struct RaceLog {
  Trainer* trainer = nullptr;
  std::vector<DecisionRecord> decisions;
  std::vector<std::vector<float>> online_before, target_before;
  int promotions = 0;
  int promoted_intact = 0;  // the incumbent afterwards is the winner's network, bit for bit
};

TrainerSink race_sink(RaceLog& log) {
  TrainerSink s;
  s.context = &log;
  s.on_switch_begin = [](void* c) {
    RaceLog& l = *static_cast<RaceLog*>(c);
    const Trainer& t = *l.trainer;
    l.online_before.clear();
    l.target_before.clear();
    for (std::uint32_t k = 0; k < t.race.candidates; ++k) {
      const std::size_t n = param_count(t.space.configs[t.race.config[k]]);
      l.online_before.push_back(copy_of(t.race.online[k], n));
      l.target_before.push_back(copy_of(t.race.target[k], n));
    }
  };
  s.on_decision = [](void* c, const DecisionRecord& r) {
    RaceLog& l = *static_cast<RaceLog*>(c);
    l.decisions.push_back(r);
    if (!r.promoted) return;
    l.promotions += 1;
    const Trainer& t = *l.trainer;
    if (l.online_before.size() <= r.race_chosen) return;
    const std::vector<float>& online = l.online_before[r.race_chosen];
    const std::vector<float>& target = l.target_before[r.race_chosen];
    if (t.online.params == t.race.online[r.race_chosen] && param_count(t.online.arch) == online.size() &&
        same_bits(t.online.params, online) && same_bits(t.target.params, target)) {
      l.promoted_intact += 1;
    }
  };
  return s;
}

// The golden race stretched to 5 evaluations.
TrainerConfig longer_race(std::uint32_t golden_index) {
  TrainerConfig c = golden_config(golden_index);
  c.total_episodes = 15;
  return c;
}

// Hashes of a run: every episode record, the final online and target
// network.
struct RunHashes {
  std::uint64_t episodes = 0;
  std::uint64_t weights = 0;
};

RunHashes run_hashes(const TrainerConfig& c) {
  TrainerBox box(c);
  Hasher episodes;
  TrainerSink sink;
  sink.context = &episodes;
  sink.on_episode = [](void* p, const EpisodeRecord& r) { hash_episode(*static_cast<Hasher*>(p), r); };
  trainer_run(*box, &sink);
  Hasher w;
  hash_mlp(w, box->online);
  hash_mlp(w, box->target);
  return RunHashes{episodes.state, w.state};
}

SearchSpace one_config_space(const ArchConfig& a) {
  SearchSpace s{};
  s.configs[0] = a;
  s.size = 1;
  return s;
}

}  // namespace

TEST_CASE("a race with no challengers over one configuration trains exactly like the fixed agent") {
  for (const ArchConfig& shape : {fixed_small(), ArchConfig{3, 16, Activation::kTanh}}) {
    for (RaceNomination nomination : {RaceNomination::kLearned, RaceNomination::kUniform}) {
      CAPTURE(shape.units);
      TrainerConfig fixed = golden_config(kSmallGolden);
      fixed.fixed_arch = shape;
      TrainerConfig race = golden_config(kRaceGolden);
      race.space = one_config_space(shape);
      race.race.challengers = 0;
      race.race.nomination = nomination;
      const RunHashes f = run_hashes(fixed);
      const RunHashes r = run_hashes(race);
      CHECK(f.episodes == r.episodes);
      CHECK(f.weights == r.weights);
    }
  }
}

TEST_CASE("one minibatch per step: until the first evaluation the incumbent trains as the fixed agent would") {
  // The challengers learn on the minibatch the incumbent draws, so neither
  // the incumbent's training nor the replay stream can tell they are there.
  TrainerConfig race = golden_config(kRaceGolden);
  race.race.interval_episodes = race.total_episodes + 1u;  // evaluates only after the final episode
  TrainerConfig fixed = golden_config(kSmallGolden);
  fixed.fixed_arch = race.space.configs[0];  // 2x32-relu, the paper space's smallest
  TrainerBox a(race), b(fixed);
  const std::size_t challenger_params = param_count(a->space.configs[a->race.config[1]]);
  const std::vector<float> challenger_init = copy_of(a->race.online[1], challenger_params);
  Hasher ha, hb;
  TrainerSink sa, sb;
  sa.context = &ha;
  sb.context = &hb;
  sa.on_episode = sb.on_episode = [](void* p, const EpisodeRecord& r) { hash_episode(*static_cast<Hasher*>(p), r); };
  // Stop one step short of the end: the final evaluation may promote.
  const std::uint64_t steps = static_cast<std::uint64_t>(race.total_episodes) * race.plant.pendulum.horizon - 1u;
  for (std::uint64_t k = 0; k < steps; ++k) {
    trainer_step(*a, &sa);
    trainer_step(*b, &sb);
  }
  CHECK(ha.state == hb.state);
  CHECK(a->total_updates == b->total_updates);
  CHECK(std::memcmp(&a->replay_rng, &b->replay_rng, sizeof(Rng)) == 0);
  CHECK(std::memcmp(a->online.params, b->online.params, param_count(b->online.arch) * sizeof(float)) == 0);
  // A challenger learned beside it all along.
  CHECK(a->total_updates > 0u);
  CHECK_FALSE(same_bits(a->race.online[1], challenger_init));
}

TEST_CASE("the golden race evaluates, promotes with the promoted network's weights intact, and nominates") {
  for (std::uint32_t index : {kRaceGolden, kRandomRaceGolden}) {
    CAPTURE(index);
    TrainerConfig c = longer_race(index);
    TrainerBox box(c);
    RaceLog log;
    log.trainer = &*box;
    const TrainerSink sink = race_sink(log);
    trainer_run(*box, &sink);
    REQUIRE(log.decisions.size() == 5u);  // episodes 3, 6, 9, 12, 15
    CHECK(log.promotions >= 1);
    CHECK(log.promoted_intact == log.promotions);
    CHECK(box->race.promotions == static_cast<std::uint32_t>(log.promotions));
    CHECK(box->switches == box->race.promotions);
    for (std::size_t k = 0; k < log.decisions.size(); ++k) {
      const DecisionRecord& r = log.decisions[k];
      CHECK(r.race_check);
      CHECK(r.race_candidates == 3u);
      CHECK(r.switched == r.promoted);
      CHECK(r.promoted == (r.sample.chosen != r.previous_index));
      CHECK(r.sample.chosen == r.race_config[r.race_chosen]);
      // Every candidate races its own configuration.
      for (std::uint32_t i = 0; i < 3u; ++i) {
        for (std::uint32_t j = i + 1u; j < 3u; ++j) CHECK(r.race_config[i] != r.race_config[j]);
        CHECK(r.race_macs[i] == arch_macs(box->space.configs[r.race_config[i]]));
        CHECK(r.race_score[i] == r.race_eval_mean[i]);  // cost weight 0
      }
      const bool last = k + 1u == log.decisions.size();
      // Every loser is replaced (not after the final evaluation); the
      // incumbent and a dethroned one stay.
      CHECK(r.race_nominated == (last ? 0u : (r.promoted ? 1u : 2u)));
      if (last) continue;
      const DecisionRecord& next = log.decisions[k + 1];
      int replaced = 0;
      for (std::uint32_t s = 0; s < 3u; ++s) {
        const bool stays = s == r.race_chosen || r.race_config[s] == r.previous_index;
        if (stays) CHECK(next.race_config[s] == r.race_config[s]);
        replaced += stays ? 0 : 1;
      }
      CHECK(replaced == r.race_nominated);
      CHECK(next.previous_index == r.sample.chosen);
    }
    // The learned controller hears every candidate's evaluation; the
    // uniform control nothing.
    const std::uint32_t fed = index == kRaceGolden ? 5u * 3u : 0u;
    CHECK(box->controller.score_updates == fed);
  }
}

TEST_CASE("the race deploys the best score of the final evaluation, and the deploy rules pick among its candidates") {
  for (float w : {0.0f, 2.0f}) {
    CAPTURE(w);
    TrainerConfig c = longer_race(kRaceGolden);
    c.select.cost_weight = w;
    TrainerBox box(c);
    RaceLog log;
    log.trainer = &*box;
    const TrainerSink sink = race_sink(log);
    trainer_run(*box, &sink);
    REQUIRE_FALSE(log.decisions.empty());
    const DecisionRecord& final_check = log.decisions.back();
    const MlpView deployed = trainer_trained_network(*box);
    CHECK(deployed.params == box->online.params);
    const float deployed_score = final_check.race_score[final_check.race_chosen];
    for (std::uint32_t s = 0; s < final_check.race_candidates; ++s) {
      CHECK_FALSE(final_check.race_score[s] > deployed_score);
      const float expected = final_check.race_eval_mean[s] -
                             w * (static_cast<float>(final_check.race_macs[s]) / 1000.0f);
      CHECK(final_check.race_score[s] == expected);
      // The controller's statistic is the return, not the cost-adjusted score.
      CHECK(box->controller.scores[final_check.race_config[s]].latest == final_check.race_eval_mean[s]);
    }
    CHECK(deployed.arch == box->space.configs[final_check.race_config[final_check.race_chosen]]);
  }

  // Hand-set evaluations: random -100; candidates 2x32 / 3x64 / 4x128 at
  // 96 / 100 / 99 (MACs 1,216 / 8,576 / 49,920).
  TrainerConfig c = longer_race(kRaceGolden);
  TrainerBox box(c);
  trainer_run(*box, nullptr);
  Trainer& t = *box;
  const ArchConfig shapes[] = {{2, 32, Activation::kRelu}, {3, 64, Activation::kRelu}, {4, 128, Activation::kRelu}};
  const float evals[] = {96.0f, 100.0f, 99.0f};
  const std::uint32_t slot_of[] = {2, 0, 1};  // slot order is not MAC order
  for (int k = 0; k < 3; ++k) {
    const int idx = search_space_find(t.space, shapes[k]);
    REQUIRE(idx >= 0);
    t.race.config[slot_of[k]] = static_cast<std::uint16_t>(idx);
    t.race.eval_mean[slot_of[k]] = evals[k];
    t.race.evaluated[slot_of[k]] = true;
  }
  t.race.random_return = -100.0f;
  CHECK(trainer_trained_network(t).params == t.online.params);  // default: the incumbent
  t.config.deploy.best_evaluated = true;
  CHECK(trainer_trained_network(t).arch == shapes[1]);
  CHECK(trainer_trained_network(t).params == t.race.online[slot_of[1]]);
  t.config.deploy.smallest_within = 2.0f;  // gap 200: >= 96 -> 2x32
  CHECK(trainer_trained_network(t).arch == shapes[0]);
  t.config.deploy.smallest_within = 0.5f;  // >= 99: 3x64 and 4x128, the smaller is 3x64
  CHECK(trainer_trained_network(t).arch == shapes[1]);
  t.race.evaluated[slot_of[1]] = false;  // a nominee's slot: not a candidate of the evaluation
  CHECK(trainer_trained_network(t).arch == shapes[2]);  // best 99, >= 98.005: 4x128 alone
}

TEST_CASE("the race starts from the smallest configuration by MACs and the grow-evaluation stream's states") {
  TrainerConfig c = golden_config(kRaceGolden);
  constexpr std::uint16_t kLayers[] = {3, 2};
  constexpr std::uint16_t kUnits[] = {64, 16};
  constexpr Activation kActs[] = {Activation::kTanh, Activation::kRelu};
  c.space = cartesian_search_space(kLayers, 2, kUnits, 2, kActs, 2);
  TrainerBox box(c);
  // 2x16 (tanh first, index 6) is the cheapest: ties go to the lower index.
  CHECK(box->space.configs[box->current] == (ArchConfig{2, 16, Activation::kTanh}));
  CHECK(box->current == 6u);
  CHECK(box->race.incumbent == 0u);
  Rng grow_rng = rng_for_stream(c.seed, RngStream::kGrowEvaluation);
  const PendulumState first = pendulum_reset(c.plant.pendulum, grow_rng);
  CHECK(box->race.eval_starts[0] == first.theta);
  CHECK(box->race.eval_starts[1] == first.omega);
  Rng report_rng = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  CHECK(box->race.eval_starts[0] != pendulum_reset(c.plant.pendulum, report_rng).theta);
  // The challengers are nominated at init and distinct.
  CHECK(box->race.config[1] != box->race.config[0]);
  CHECK(box->race.config[2] != box->race.config[0]);
  CHECK(box->race.config[1] != box->race.config[2]);
}

TEST_CASE("nominees restart from the incumbent by distillation, or from scratch") {
  for (RaceRestart restart : {RaceRestart::kDistill, RaceRestart::kScratch}) {
    TrainerConfig c = longer_race(kRaceGolden);
    c.race.restart = restart;
    TrainerBox box(c);
    RaceLog log;
    log.trainer = &*box;
    const TrainerSink sink = race_sink(log);
    trainer_run(*box, &sink);
    int distilled = 0;
    for (const DecisionRecord& r : log.decisions) {
      if (r.race_nominated == 0u) continue;
      if (restart == RaceRestart::kScratch) {
        CHECK(r.transfer_mode == TransferMode::kOverlap);
        CHECK(r.distill_steps == 0u);
        continue;
      }
      distilled += 1;
      CHECK(r.transfer_mode == TransferMode::kPreserveDistill);
      CHECK(r.distill_steps <= r.race_nominated * c.transfer.distill_max_steps);
      // The least faithful restart either met the distillation targets or
      // ran out of steps.
      const bool met = r.q_drift_rel_rmse_after <= c.transfer.distill_tolerance &&
                       r.greedy_agreement_after >= c.transfer.distill_agreement;
      CHECK((met || r.distill_steps >= c.transfer.distill_max_steps));
    }
    if (restart == RaceRestart::kDistill) CHECK(distilled >= 1);
  }
}

TEST_CASE("a race checkpoint taken mid-run resumes bit for bit, every candidate included") {
  for (std::uint32_t index : {kRaceGolden, kRandomRaceGolden}) {
    CAPTURE(index);
    const TrainerConfig c = longer_race(index);
    TrainerBox straight(c);
    trainer_run(*straight, nullptr);

    TrainerBox first(c);
    for (int k = 0; k < 7 * 40 + 13; ++k) trainer_step(*first, nullptr);  // mid-episode, after two evaluations
    REQUIRE(first->race.checks == 2u);
    std::vector<std::uint8_t> bytes(checkpoint_size(*first));
    std::size_t written = 0;
    REQUIRE(checkpoint_save(*first, bytes.data(), bytes.size(), &written).ok());
    std::size_t capacity = 0;
    REQUIRE(checkpoint_capacity(c, &capacity).ok());
    CHECK(written <= capacity);
    TrainerBox resumed(c);
    const Status s = checkpoint_load(*resumed, bytes.data(), written);
    INFO(s.message);
    REQUIRE(s.ok());
    trainer_run(*resumed, nullptr);
    CHECK(resumed->current == straight->current);
    CHECK(resumed->race.incumbent == straight->race.incumbent);
    CHECK(resumed->race.promotions == straight->race.promotions);
    for (std::uint32_t k = 0; k < straight->race.candidates; ++k) {
      REQUIRE(resumed->race.config[k] == straight->race.config[k]);
      const std::size_t n = param_count(straight->space.configs[straight->race.config[k]]);
      CHECK(std::memcmp(straight->race.online[k], resumed->race.online[k], n * sizeof(float)) == 0);
      CHECK(std::memcmp(straight->race.target[k], resumed->race.target[k], n * sizeof(float)) == 0);
      CHECK(resumed->race.eval_mean[k] == straight->race.eval_mean[k]);
    }
    CHECK(resumed->online.params == resumed->race.online[resumed->race.incumbent]);
  }
}

TEST_CASE("a race checkpoint that names duplicate candidates is refused") {
  const TrainerConfig c = golden_config(kRaceGolden);
  TrainerBox t(c);
  for (int k = 0; k < 4 * 40; ++k) trainer_step(*t, nullptr);
  t->race.config[2] = t->race.config[1];
  std::vector<std::uint8_t> bytes(checkpoint_size(*t));
  std::size_t written = 0;
  REQUIRE(checkpoint_save(*t, bytes.data(), bytes.size(), &written).ok());
  TrainerBox other(c);
  const Status s = checkpoint_load(*other, bytes.data(), written);
  CHECK(s.code == StatusCode::kCorruptData);
  CHECK(std::string(s.message).find("race") != std::string::npos);
}

TEST_CASE("bad race and select values are refused at init with one clear message naming them") {
  struct Case {
    const char* what;
    void (*edit)(TrainerConfig&);
    const char* needle;
  };
  const Case cases[] = {
      {"K over the maximum", [](TrainerConfig& c) { c.race.challengers = kMaxChallengers + 1u; }, "race.challengers"},
      {"K = |space|", [](TrainerConfig& c) {
         c.space = one_config_space(fixed_small());
         c.race.challengers = 1;
       }, "race.challengers"},
      {"negative cost weight", [](TrainerConfig& c) { c.select.cost_weight = -0.5f; }, "select.cost_weight"},
      {"NaN cost weight", [](TrainerConfig& c) { c.select.cost_weight = std::numeric_limits<float>::quiet_NaN(); },
       "select.cost_weight"},
      {"infinite cost weight", [](TrainerConfig& c) { c.select.cost_weight = std::numeric_limits<float>::infinity(); },
       "select.cost_weight"},
      {"no eval episodes", [](TrainerConfig& c) { c.race.eval_episodes = 0; }, "race.eval_episodes"},
      {"too many eval episodes", [](TrainerConfig& c) { c.race.eval_episodes = kMaxRaceEvalEpisodes + 1u; },
       "race.eval_episodes"},
      {"zero interval", [](TrainerConfig& c) { c.race.interval_episodes = 0; }, "race.interval"},
      {"unknown nomination", [](TrainerConfig& c) { c.race.nomination = static_cast<RaceNomination>(2); },
       "race.nomination"},
      {"unknown restart", [](TrainerConfig& c) { c.race.restart = static_cast<RaceRestart>(2); }, "race.restart"},
  };
  for (const Case& k : cases) {
    TrainerConfig c = golden_config(kRaceGolden);
    k.edit(c);
    const Status s = trainer_config_validate(c);
    INFO(k.what << ": " << s.message);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(k.needle) != std::string::npos);
    CHECK(std::string(s.message).find('\n') == std::string::npos);
    std::size_t bytes = 0;
    CHECK_FALSE(trainer_storage_bytes(c, &bytes).ok());
  }
  // The race and select values are checked for every agent, like grow's.
  TrainerConfig nas = golden_config(0);
  nas.select.cost_weight = -1.0f;
  CHECK_FALSE(trainer_config_validate(nas).ok());
  nas = golden_config(0);
  nas.race.challengers = 9;
  CHECK_FALSE(trainer_config_validate(nas).ok());
}

TEST_CASE("the race's footprint holds K + 1 online and target networks at the largest size") {
  for (std::uint32_t k = 0; k <= kMaxChallengers; ++k) {
    CAPTURE(k);
    TrainerConfig c = golden_config(kRaceGolden);
    c.race.challengers = k;
    TrainerFootprint fp;
    REQUIRE(trainer_footprint(c, &fp).ok());
    const std::size_t floats = 2u * (k + 1u) * fp.max_params + 2u * c.race.eval_episodes;
    CHECK(fp.race >= floats * sizeof(float));
    CHECK(fp.race < floats * sizeof(float) + 64u * (2u * (k + 1u) + 1u));
    CHECK(fp.networks == 0u);  // the pool is not used
    CHECK(fp.kept == 0u);
    CHECK(fp.distillation == (k > 0u ? 2u * ((fp.max_params * 4u + 63u) / 64u * 64u) : 0u));
    CHECK(fp.total == fp.networks + fp.gradients + fp.activations + fp.replay + fp.probes + fp.distillation +
                          fp.kept + fp.race);
    c.race.restart = RaceRestart::kScratch;
    REQUIRE(trainer_footprint(c, &fp).ok());
    CHECK(fp.distillation == 0u);
  }
  // Every golden agent, the races included, fits the scenario's storage.
  for (std::uint32_t a = 0; a < kGoldenAgentCount; ++a) {
    std::size_t bytes = 0;
    REQUIRE(trainer_storage_bytes(golden_config(a), &bytes).ok());
    CHECK(bytes <= golden_storage_bytes());
  }
  TrainerFootprint fixed;
  REQUIRE(trainer_footprint(golden_config(kSmallGolden), &fixed).ok());
  CHECK(fixed.race == 0u);
}
