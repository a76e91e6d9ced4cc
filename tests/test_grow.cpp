// The grow agent (nasdqn/grow.h): growth that changes nothing learned, a
// one-rung ladder that is the fixed agent bit for bit, its tests, its
// deployment rules, its checkpoint, and every bad value refused at init.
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

constexpr int kGrowGolden = 6;

// States across the whole circle, not only the probes' box.
std::vector<float> test_states(int n) {
  std::vector<float> x;
  Rng rng = rng_from_seed(77);
  for (int k = 0; k < n; ++k) {
    PendulumState s;
    s.theta = rng_uniform(rng, -3.1f, 3.1f);
    s.omega = rng_uniform(rng, -8.0f, 8.0f);
    float obs[kObservationSize];
    pendulum_observe(s, obs);
    x.insert(x.end(), obs, obs + kObservationSize);
  }
  return x;
}

std::vector<float> q_of(const MlpView& net, const std::vector<float>& x) {
  const std::uint32_t n = static_cast<std::uint32_t>(x.size() / kObservationSize);
  std::vector<float> a(n * 1024u), b(n * 1024u), q(n * kActionCount);
  mlp_forward(net, x.data(), n, a.data(), b.data(), q.data());
  return q;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Records the online and target Q-values when an update begins and checks
// them against the grown networks when its record arrives.
struct GrowthWatch {
  Trainer* trainer = nullptr;
  std::vector<float> states;
  std::vector<float> online_before, target_before;
  int growths = 0;
  int exact = 0;
  int checks = 0;
};

TrainerSink watch_sink(GrowthWatch& w) {
  TrainerSink s;
  s.context = &w;
  s.on_switch_begin = [](void* c) {
    GrowthWatch& g = *static_cast<GrowthWatch*>(c);
    g.online_before = q_of(g.trainer->online, g.states);
    g.target_before = q_of(g.trainer->target, g.states);
  };
  s.on_decision = [](void* c, const DecisionRecord& r) {
    GrowthWatch& g = *static_cast<GrowthWatch*>(c);
    g.checks += r.grow_check ? 1 : 0;
    if (!r.grew) return;
    g.growths += 1;
    const bool online_same = same_bits(g.online_before, q_of(g.trainer->online, g.states));
    const bool target_same = same_bits(g.target_before, q_of(g.trainer->target, g.states));
    if (online_same && target_same && r.transfer_exact && r.q_drift_max == 0.0f) g.exact += 1;
  };
  return s;
}

// The golden grow agent stretched so that it climbs every rung of a
// four-rung ladder of widening and deepening steps.
TrainerConfig climbing_config() {
  TrainerConfig c = golden_config(kGrowGolden);
  ArchLadder l{};
  l.rungs[0] = ArchConfig{1, 8, Activation::kRelu};
  l.rungs[1] = ArchConfig{1, 16, Activation::kRelu};  // widen
  l.rungs[2] = ArchConfig{2, 16, Activation::kRelu};  // deepen
  l.rungs[3] = ArchConfig{3, 24, Activation::kRelu};  // both
  l.size = 4;
  c.grow.ladder = l;
  c.grow.stop_when_unhelped = false;
  c.total_episodes = 14;
  return c;
}

}  // namespace

TEST_CASE("every growth leaves the online and the target network's Q-values bit-identical") {
  TrainerBox box(climbing_config());
  GrowthWatch w;
  w.trainer = box.trainer.get();
  w.states = test_states(200);
  const TrainerSink sink = watch_sink(w);
  trainer_run(*box, &sink);
  CHECK(w.growths == 3);  // 1x8 -> 1x16 -> 2x16 -> 3x24
  CHECK(w.exact == w.growths);
  CHECK(box->current == 3u);
  CHECK(box->grow.growths == 3u);
}

TEST_CASE("a growth keeps the whole replay memory and the target sync schedule") {
  TrainerConfig c = climbing_config();
  TrainerBox box(c);
  std::uint32_t replay_before = 0, replay_after = 1;
  bool saw = false;
  TrainerSink sink;
  struct Ctx { std::uint32_t* before; std::uint32_t* after; bool* saw; } ctx{&replay_before, &replay_after, &saw};
  sink.context = &ctx;
  sink.on_decision = [](void* p, const DecisionRecord& r) {
    if (!r.grew) return;
    Ctx& x = *static_cast<Ctx*>(p);
    *x.before = r.replay_before;
    *x.after = r.replay_after;
    *x.saw = true;
  };
  trainer_run(*box, &sink);
  REQUIRE(saw);
  CHECK(replay_before == replay_after);
  // 14 x 40 pushes into a ring of 400: full, so nothing was ever pruned.
  CHECK(box->replay.size == c.dqn.replay_capacity);
}

TEST_CASE("grow with a one-rung ladder trains exactly like the fixed agent of that shape") {
  for (const ArchConfig& shape : {fixed_small(), ArchConfig{2, 16, Activation::kTanh}}) {
    TrainerConfig fixed = golden_config(2);
    fixed.fixed_arch = shape;
    TrainerConfig grow = golden_config(kGrowGolden);
    grow.grow.ladder = ArchLadder{};
    grow.grow.ladder.rungs[0] = shape;
    grow.grow.ladder.size = 1;
    struct Hashes { Hasher episodes; };
    auto run = [](const TrainerConfig& c, Hashes& h) {
      TrainerBox box(c);
      TrainerSink sink;
      sink.context = &h;
      sink.on_episode = [](void* p, const EpisodeRecord& r) { hash_episode(static_cast<Hashes*>(p)->episodes, r); };
      trainer_run(*box, &sink);
      Hasher w;
      hash_mlp(w, box->online);
      hash_mlp(w, box->target);
      return w.state;
    };
    Hashes hf, hg;
    const std::uint64_t wf = run(fixed, hf);
    const std::uint64_t wg = run(grow, hg);
    CHECK(hf.episodes.state == hg.episodes.state);
    CHECK(wf == wg);
  }
}

TEST_CASE("the golden grow agent really grows, and checks after the final episode") {
  TrainerBox box(golden_config(kGrowGolden));
  GrowthWatch w;
  w.trainer = box.trainer.get();
  w.states = test_states(50);
  const TrainerSink sink = watch_sink(w);
  trainer_run(*box, &sink);
  CHECK(w.growths >= 1);
  CHECK(w.exact == w.growths);
  CHECK(w.checks == 3);  // episodes 3, 6, 9
  CHECK(box->grow.snapshot_kept[box->current]);
}

TEST_CASE("at the ceiling a plateau does not grow; after a growth that did not help, growth stops") {
  // Tolerance 1 = the whole scale: a check is at the ceiling as soon as the
  // rung's best beats the random policy, and then nothing grows however
  // flat it is.
  TrainerConfig ceiling = climbing_config();
  ceiling.grow.plateau_tolerance = 1.0f;
  TrainerBox a(ceiling);
  std::vector<DecisionRecord> records;
  TrainerSink sink;
  sink.context = &records;
  sink.on_decision = [](void* p, const DecisionRecord& r) { static_cast<std::vector<DecisionRecord>*>(p)->push_back(r); };
  trainer_run(*a, &sink);
  int at_ceiling = 0;
  for (const DecisionRecord& r : records) {
    CHECK(r.plateau);  // patience 0: every check is a plateau
    if (!r.at_ceiling) continue;
    at_ceiling += 1;
    CHECK_FALSE(r.grew);
    CHECK(r.headroom <= r.tolerance_return);
  }
  CHECK(at_ceiling >= 1);

  // With stop_when_unhelped the climb ends at the first rung whose best
  // evaluation did not beat the rung below; it never shrinks.
  TrainerConfig stop = climbing_config();
  stop.grow.stop_when_unhelped = true;
  TrainerBox b(stop);
  trainer_run(*b, nullptr);
  const GrowState& g = b->grow;
  if (g.frozen) {
    REQUIRE(b->current >= 1u);
    CHECK_FALSE(g.snapshot_eval[b->current] > g.snapshot_eval[b->current - 1u]);
  } else {
    CHECK(b->current == 3u);
  }
}

TEST_CASE("the check's start states come from the grow-evaluation stream, not the report's") {
  TrainerBox box(golden_config(kGrowGolden));
  Rng grow_rng = rng_for_stream(box->config.seed, RngStream::kGrowEvaluation);
  const PendulumState first = pendulum_reset(box->config.plant.pendulum, grow_rng);
  CHECK(box->grow.eval_starts[0] == first.theta);
  CHECK(box->grow.eval_starts[1] == first.omega);
  Rng report_rng = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  const PendulumState report_first = pendulum_reset(box->config.plant.pendulum, report_rng);
  CHECK(box->grow.eval_starts[0] != report_first.theta);
  CHECK(box->grow.bound == static_cast<float>(box->config.plant.pendulum.horizon));
  CHECK(box->grow.random_return < box->grow.bound);
}

TEST_CASE("deploy: the final network by default, the best-evaluated one, or the smallest within X%") {
  TrainerConfig c = climbing_config();
  TrainerBox box(c);
  trainer_run(*box, nullptr);
  Trainer& t = *box;
  REQUIRE(t.current == 3u);
  // Hand-set evaluations: random -100, rungs 0..3 at 50, 96, 100, 99.
  t.grow.random_return = -100.0f;
  const float evals[] = {50.0f, 96.0f, 100.0f, 99.0f};
  for (int k = 0; k < 4; ++k) {
    t.grow.snapshot_kept[k] = true;
    t.grow.snapshot_eval[k] = evals[k];
  }
  CHECK(trainer_trained_network(t).params == t.online.params);  // default
  t.config.deploy.best_evaluated = true;
  CHECK(trainer_trained_network(t).arch == t.space.configs[2]);
  CHECK(trainer_trained_network(t).params == t.grow.snapshots[2]);
  // Gap to random 200: within 2% is >= 96 -> rung 1; within 1% >= 98 -> rung 2.
  t.config.deploy.smallest_within = 2.0f;
  CHECK(trainer_trained_network(t).arch == t.space.configs[1]);
  t.config.deploy.smallest_within = 1.0f;
  CHECK(trainer_trained_network(t).arch == t.space.configs[2]);
  t.config.deploy.smallest_within = 100.0f;
  CHECK(trainer_trained_network(t).arch == t.space.configs[0]);
  // Negative returns: the rule is a share of the gap, so it still holds.
  const float negative[] = {-90.0f, -52.0f, -50.0f, -51.0f};
  for (int k = 0; k < 4; ++k) t.grow.snapshot_eval[k] = negative[k];
  t.config.deploy.smallest_within = 5.0f;  // gap 50: >= -52.5 -> rung 1
  CHECK(trainer_trained_network(t).arch == t.space.configs[1]);
  // Best no better than random: the gap is empty and the best is deployed.
  t.grow.random_return = 0.0f;
  CHECK(trainer_trained_network(t).arch == t.space.configs[2]);
}

TEST_CASE("a grow checkpoint taken mid-run resumes bit for bit, kept networks included") {
  const TrainerConfig c = climbing_config();
  TrainerBox straight(c);
  trainer_run(*straight, nullptr);

  TrainerBox first(c);
  for (int k = 0; k < 7 * 40 + 13; ++k) trainer_step(*first, nullptr);  // mid-episode, after a growth
  REQUIRE(first->grow.growths >= 1u);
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
  Hasher a, b;
  hash_mlp(a, straight->online);
  hash_mlp(a, straight->target);
  hash_mlp(b, resumed->online);
  hash_mlp(b, resumed->target);
  CHECK(a.state == b.state);
  for (std::uint16_t r = 0; r < straight->space.size; ++r) {
    CHECK(straight->grow.snapshot_kept[r] == resumed->grow.snapshot_kept[r]);
    if (!straight->grow.snapshot_kept[r]) continue;
    CHECK(std::memcmp(straight->grow.snapshots[r], resumed->grow.snapshots[r],
                      param_count(straight->space.configs[r]) * sizeof(float)) == 0);
  }
}

TEST_CASE("bad grow and deploy values are refused at init with one clear message") {
  struct Case {
    const char* what;
    void (*edit)(TrainerConfig&);
    const char* needle;
  };
  const Case cases[] = {
      {"empty ladder", [](TrainerConfig& c) { c.grow.ladder.size = 0; }, "grow.ladder"},
      {"tanh deepening", [](TrainerConfig& c) {
         c.grow.ladder.size = 2;
         c.grow.ladder.rungs[0] = ArchConfig{2, 16, Activation::kTanh};
         c.grow.ladder.rungs[1] = ArchConfig{3, 16, Activation::kTanh};
       }, "not exact"},
      {"narrowing", [](TrainerConfig& c) {
         c.grow.ladder.size = 2;
         c.grow.ladder.rungs[0] = ArchConfig{2, 64, Activation::kRelu};
         c.grow.ladder.rungs[1] = ArchConfig{3, 32, Activation::kRelu};
       }, "strictly"},
      {"same shape twice", [](TrainerConfig& c) {
         c.grow.ladder.size = 2;
         c.grow.ladder.rungs[0] = ArchConfig{2, 64, Activation::kRelu};
         c.grow.ladder.rungs[1] = ArchConfig{2, 64, Activation::kRelu};
       }, "strictly"},
      {"activation change", [](TrainerConfig& c) {
         c.grow.ladder.size = 2;
         c.grow.ladder.rungs[0] = ArchConfig{2, 64, Activation::kRelu};
         c.grow.ladder.rungs[1] = ArchConfig{2, 128, Activation::kTanh};
       }, "activation"},
      {"negative tolerance", [](TrainerConfig& c) { c.grow.plateau_tolerance = -0.1f; }, "plateau_tolerance"},
      {"NaN tolerance", [](TrainerConfig& c) { c.grow.plateau_tolerance = std::numeric_limits<float>::quiet_NaN(); },
       "plateau_tolerance"},
      {"no eval episodes", [](TrainerConfig& c) { c.grow.eval_episodes = 0; }, "eval_episodes"},
      {"patience too long", [](TrainerConfig& c) { c.grow.patience = 17; }, "patience"},
      {"zero interval", [](TrainerConfig& c) { c.grow.interval_episodes = 0; }, "grow.interval"},
      {"X above 100", [](TrainerConfig& c) { c.deploy.smallest_within = 100.5f; }, "smallest_within"},
      {"X below 0", [](TrainerConfig& c) { c.deploy.smallest_within = -1.0f; }, "smallest_within"},
      {"X NaN", [](TrainerConfig& c) { c.deploy.smallest_within = std::numeric_limits<float>::quiet_NaN(); },
       "smallest_within"},
  };
  for (const Case& k : cases) {
    TrainerConfig c = golden_config(kGrowGolden);
    k.edit(c);
    const Status s = trainer_config_validate(c);
    INFO(k.what << ": " << s.message);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(k.needle) != std::string::npos);
    CHECK(std::string(s.message).find('\n') == std::string::npos);
    std::size_t bytes = 0;
    CHECK_FALSE(trainer_storage_bytes(c, &bytes).ok());
  }
}

TEST_CASE("grow's footprint holds one kept network per rung and the check's start states") {
  TrainerConfig c = climbing_config();
  TrainerFootprint fp;
  REQUIRE(trainer_footprint(c, &fp).ok());
  std::size_t floats = 0;
  for (std::uint16_t k = 0; k < c.grow.ladder.size; ++k) floats += param_count(c.grow.ladder.rungs[k]);
  floats += 2u * c.grow.eval_episodes;
  CHECK(fp.kept >= floats * sizeof(float));
  CHECK(fp.kept < floats * sizeof(float) + 64u * (c.grow.ladder.size + 1u));
  CHECK(fp.distillation == 0u);
  TrainerConfig fixed = golden_config(2);
  REQUIRE(trainer_footprint(fixed, &fp).ok());
  CHECK(fp.kept == 0u);
}
