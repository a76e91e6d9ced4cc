// Trainer init: every bad configuration is a clear status, storage needs are
// exact, and the run phase does what the configuration says.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/hash.h"
#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {
Status init_with(const TrainerConfig& c) {
  std::size_t bytes = 0;
  const Status s = trainer_storage_bytes(c, &bytes);
  if (!s.ok()) return s;
  auto block = nasdqn_test::aligned_block(bytes);
  auto t = std::make_unique<Trainer>();
  return trainer_init(t.get(), c, block.get(), bytes);
}
}  // namespace

TEST_CASE("every invalid field is rejected at init with a message naming it") {
  struct Case {
    const char* what;
    void (*mutate)(TrainerConfig&);
    const char* needle;
  };
  const Case cases[] = {
      {"M = 0", [](TrainerConfig& c) { c.interval_episodes = 0; }, "interval_episodes"},
      {"no episodes", [](TrainerConfig& c) { c.total_episodes = 0; }, "total_episodes"},
      {"empty space", [](TrainerConfig& c) { c.space.size = 0; }, "search space"},
      {"duplicate config", [](TrainerConfig& c) { c.space.configs[1] = c.space.configs[0]; }, "twice"},
      {"k = 0", [](TrainerConfig& c) { c.controller.top_k = 0; }, "top_k"},
      {"tau <= 0", [](TrainerConfig& c) { c.controller.temperature = 0.0f; }, "temperature"},
      {"tau NaN", [](TrainerConfig& c) { c.controller.temperature = NAN; }, "temperature"},
      {"zero replay", [](TrainerConfig& c) { c.dqn.replay_capacity = 0; }, "replay_capacity"},
      {"huge replay", [](TrainerConfig& c) { c.dqn.replay_capacity = 1u << 25; }, "replay_capacity"},
      {"lr Inf", [](TrainerConfig& c) { c.dqn.learning_rate = INFINITY; }, "learning_rate"},
      {"gamma NaN", [](TrainerConfig& c) { c.dqn.gamma = NAN; }, "gamma"},
      {"bad units", [](TrainerConfig& c) { c.space.configs[0].units = 0; }, "units"},
      {"too deep", [](TrainerConfig& c) { c.space.configs[0].layers = 9; }, "layers"},
      {"unknown activation", [](TrainerConfig& c) { c.space.configs[0].activation = static_cast<Activation>(7); }, "activation"},
      {"prune NaN", [](TrainerConfig& c) { c.prune_keep_fraction = NAN; }, "prune_keep_fraction"},
      {"prune > 1", [](TrainerConfig& c) { c.prune_keep_fraction = 1.5f; }, "prune_keep_fraction"},
      {"no probes", [](TrainerConfig& c) { c.probe_states = 0; }, "probe_states"},
      {"pendulum dt", [](TrainerConfig& c) { c.plant.pendulum.dt = -1.0f; }, "dt"},
      {"fixed arch", [](TrainerConfig& c) { c.agent = AgentKind::kFixed; c.fixed_arch.units = 5000; }, "units"},
      {"agent kind", [](TrainerConfig& c) { c.agent = static_cast<AgentKind>(9); }, "agent"},
      {"race K over max", [](TrainerConfig& c) { c.agent = AgentKind::kRace; c.race.challengers = 5; }, "race.challengers"},
      {"race eval", [](TrainerConfig& c) { c.agent = AgentKind::kRace; c.race.eval_episodes = 0; }, "race.eval_episodes"},
      {"cost weight < 0", [](TrainerConfig& c) { c.select.cost_weight = -1.0f; }, "select.cost_weight"},
      {"cost weight NaN", [](TrainerConfig& c) { c.select.cost_weight = NAN; }, "select.cost_weight"},
  };
  for (const Case& k : cases) {
    CAPTURE(k.what);
    TrainerConfig c;
    k.mutate(c);
    const Status s = init_with(c);
    CHECK(!s.ok());
    CHECK(std::string(s.message).find(k.needle) != std::string::npos);
  }
}

TEST_CASE("storage: too small, misaligned or null is refused; the reported size is exact") {
  const TrainerConfig c = golden_config(0);
  std::size_t bytes = 0;
  REQUIRE(trainer_storage_bytes(c, &bytes).ok());
  auto block = nasdqn_test::aligned_block(bytes + 128);
  auto t = std::make_unique<Trainer>();
  CHECK(trainer_init(t.get(), c, block.get(), bytes - 1).code == StatusCode::kBufferTooSmall);
  CHECK(trainer_init(t.get(), c, static_cast<char*>(block.get()) + 4, bytes).code == StatusCode::kInvalidArgument);
  CHECK(trainer_init(t.get(), c, nullptr, bytes).code == StatusCode::kInvalidArgument);
  CHECK(trainer_init(t.get(), c, block.get(), bytes).ok());
  CHECK(t->footprint.total == bytes);
  // Every carved buffer lies inside the block.
  const char* lo = static_cast<const char*>(block.get());
  const char* hi = lo + bytes;
  const char* last = reinterpret_cast<const char*>(t->probe_scratch_b);
  CHECK(last >= lo);
  CHECK(last < hi);
  CHECK(reinterpret_cast<const char*>(t->replay.words + t->replay.capacity * replay_slot_words(3)) <= hi);
}

TEST_CASE("the footprint follows the search space: paper space vs a microcontroller-sized one") {
  TrainerConfig paper;
  TrainerFootprint fp;
  REQUIRE(trainer_footprint(paper, &fp).ok());
  CHECK(fp.max_params == 50435u);  // 4x128 is the largest configuration
  CHECK(fp.networks == 4u * ((50435u * 4u + 63u) / 64u * 64u));
  CHECK(fp.replay == (50000u * replay_slot_bytes(3) + 63u) / 64u * 64u);
  CHECK(fp.total == fp.networks + fp.gradients + fp.activations + fp.replay + fp.probes);

  TrainerConfig mcu;
  constexpr std::uint16_t kLayers[] = {1, 2};
  constexpr std::uint16_t kUnits[] = {8, 16};
  constexpr Activation kActs[] = {Activation::kRelu, Activation::kTanh};
  mcu.space = cartesian_search_space(kLayers, 2, kUnits, 2, kActs, 2);
  mcu.dqn.replay_capacity = 1000;
  mcu.dqn.batch_size = 16;
  TrainerFootprint small;
  REQUIRE(trainer_footprint(mcu, &small).ok());
  CHECK(small.max_params == param_count(ArchConfig{2, 16, Activation::kRelu}));
  CHECK(small.total < fp.total / 20);
}

TEST_CASE("episodes last the horizon, updates start at learning_starts, epsilon decays per episode") {
  TrainerConfig c = golden_config(2);
  c.total_episodes = 3;
  TrainerBox box(c);
  std::vector<EpisodeRecord> episodes;
  TrainerSink sink;
  sink.context = &episodes;
  sink.on_episode = [](void* ctx, const EpisodeRecord& r) { static_cast<std::vector<EpisodeRecord>*>(ctx)->push_back(r); };
  trainer_run(*box, &sink);
  REQUIRE(episodes.size() == 3u);
  CHECK(box->total_steps == 120u);
  // learning_starts = 50: the first update runs on the 50th step.
  CHECK(box->total_updates == 120u - 49u);
  CHECK(episodes[0].updates == 0u);
  CHECK(episodes[1].updates == 31u);
  CHECK(episodes[0].epsilon == 1.0f);
  CHECK(episodes[1].epsilon == 0.9f);
  CHECK(episodes[2].epsilon == 0.9f * 0.9f);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(episodes[k].episode == k + 1);
    CHECK(episodes[k].steps == 40u);
  }
  CHECK(trainer_finished(*box));
  trainer_step(*box, &sink);  // a no-op once finished
  CHECK(box->total_steps == 120u);
}

TEST_CASE("same seed, same run; the environment stream is shared across agent kinds") {
  TrainerConfig a = golden_config(3);
  a.total_episodes = 2;
  TrainerBox x(a), y(a);
  trainer_run(*x, nullptr);
  trainer_run(*y, nullptr);
  CHECK(std::memcmp(x->online.params, y->online.params, param_count(x->online.arch) * sizeof(float)) == 0);
  // Different agents with one seed see the same initial states.
  TrainerConfig b = golden_config(4);
  TrainerBox p(a), q(b);
  trainer_step(*p, nullptr);
  trainer_step(*q, nullptr);
  CHECK(p->env_rng.s[0] == q->env_rng.s[0]);
  CHECK(p->env_rng.s[3] == q->env_rng.s[3]);
}

TEST_CASE("the pendulum's horizon is a time limit: its last transition is truncated, whatever bootstraps") {
  TrainerConfig c = golden_config(2);
  c.total_episodes = 1;
  for (const bool bootstrap : {false, true}) {
    c.dqn.bootstrap_on_time_limit = bootstrap;
    TrainerBox run(c);
    trainer_run(*run, nullptr);
    CHECK(replay_at(run->replay, run->replay.size - 1).end == TransitionEnd::kTruncated);
    CHECK(replay_at(run->replay, 0).end == TransitionEnd::kContinues);
  }
  CHECK_FALSE(transition_bootstraps(TransitionEnd::kTruncated, false));
  CHECK(transition_bootstraps(TransitionEnd::kTruncated, true));
  CHECK_FALSE(transition_bootstraps(TransitionEnd::kTerminated, true));
  CHECK(transition_bootstraps(TransitionEnd::kContinues, false));
}

namespace {

// The settings that make plain SGD blow up within a few updates: a huge
// step, and neither the gradient clip nor the Huber clip holding it back.
TrainerConfig diverging(std::uint32_t agent_index) {
  TrainerConfig c = golden_config(agent_index);
  c.dqn.learning_rate = 100.0f;
  c.dqn.grad_clip = 1e30f;
  c.dqn.huber_delta = 1e30f;
  return c;
}

void collect_episode(void* ctx, const EpisodeRecord& r) {
  static_cast<std::vector<EpisodeRecord>*>(ctx)->push_back(r);
}

}  // namespace

TEST_CASE("divergence: the first non-finite TD error stops the trainer where it happened") {
  for (const std::uint32_t agent : {3u, 7u}) {  // medium; race, whose every candidate is checked
    CAPTURE(golden_agent_name(agent));
    TrainerBox box(diverging(agent));
    std::vector<EpisodeRecord> episodes;
    TrainerSink sink;
    sink.context = &episodes;
    sink.on_episode = collect_episode;
    trainer_run(*box, &sink);
    REQUIRE(trainer_diverged(*box));
    CHECK_FALSE(trainer_finished(*box));
    const Divergence d = box->divergence;
    CHECK(d.kind != DivergenceKind::kNone);
    // Updates start at step 50 (episode 2 of 40-step episodes); plain SGD
    // at rate 100 overflows within a few of them.
    CHECK(d.episode >= 2u);
    CHECK(d.episode <= 3u);
    CHECK(d.total_step == box->total_steps);
    CHECK(episodes.size() == d.episode - (d.episode_step == 0u ? 0u : 1u));
    // Nothing moves any more, and the state is not saved over a good checkpoint.
    const std::uint64_t steps = box->total_steps;
    const StepEvents after = trainer_step(*box, &sink);
    CHECK_FALSE(after.diverged);
    CHECK(box->total_steps == steps);
    trainer_run_episode(*box, &sink);
    CHECK(box->total_steps == steps);
    std::vector<std::uint8_t> out(1u << 20);
    std::size_t written = 0;
    CHECK(checkpoint_save(*box, out.data(), out.size(), &written).code == StatusCode::kFailedPrecondition);
  }
}

TEST_CASE("divergence: loading the last finite checkpoint brings the same trainer back") {
  // The way back in-process: the checkpoint saved before the divergence,
  // loaded into the diverged trainer, clears the divergence and replays
  // the same run (which, deterministic, diverges again at the same step).
  TrainerBox box(diverging(3));
  trainer_run_episode(*box, nullptr);
  REQUIRE_FALSE(trainer_diverged(*box));
  std::vector<std::uint8_t> good(checkpoint_size(*box));
  std::size_t written = 0;
  REQUIRE(checkpoint_save(*box, good.data(), good.size(), &written).ok());
  const std::uint64_t saved_steps = box->total_steps;
  trainer_run(*box, nullptr);
  REQUIRE(trainer_diverged(*box));
  const Divergence first = box->divergence;

  REQUIRE(checkpoint_load(*box, good.data(), written).ok());
  CHECK_FALSE(trainer_diverged(*box));
  CHECK(box->divergence.kind == DivergenceKind::kNone);
  CHECK(box->total_steps == saved_steps);
  trainer_step(*box, nullptr);
  CHECK(box->total_steps == saved_steps + 1u);
  trainer_run(*box, nullptr);
  REQUIRE(trainer_diverged(*box));
  CHECK(box->divergence.kind == first.kind);
  CHECK(box->divergence.total_step == first.total_step);
}

TEST_CASE("divergence: a parameter gone non-finite is found by the scan at the episode's end") {
  // Before learning starts no TD error is computed; a corrupted weight is
  // then caught at the end of the episode, and that episode still reported.
  TrainerConfig c = golden_config(3);
  c.dqn.learning_starts = 400;
  TrainerBox box(c);
  std::vector<EpisodeRecord> episodes;
  TrainerSink sink;
  sink.context = &episodes;
  sink.on_episode = collect_episode;
  trainer_run_episode(*box, &sink);
  REQUIRE_FALSE(trainer_diverged(*box));
  box->online.params[5] = std::nanf("");
  StepEvents events;
  while (!events.diverged && box->episode_step < 1000u) events = trainer_step(*box, &sink);
  REQUIRE(events.diverged);
  CHECK(events.episode_ended);
  CHECK(box->divergence.kind == DivergenceKind::kParameters);
  CHECK(box->divergence.episode == 2u);
  CHECK(box->divergence.episode_step == 0u);
  CHECK(episodes.size() == 2u);
  CHECK(std::string(divergence_kind_text(DivergenceKind::kParameters)) == "the network's parameters");
  CHECK(std::string(divergence_kind_text(DivergenceKind::kTdError)) == "the TD error");
  CHECK(std::string(divergence_kind_text(DivergenceKind::kNone)) == "none");
}

TEST_CASE("divergence: the scan every finite_check_every updates, and 0 refused") {
  TrainerConfig c = golden_config(3);
  c.dqn.finite_check_every = 0;
  CHECK(init_with(c).code == StatusCode::kInvalidArgument);
  // An infinite output bias mid-run is found within the episode, by the
  // next update's TD errors or by the scan after it, not at the episode's end.
  c.dqn.finite_check_every = 1;
  TrainerBox box(c);
  trainer_run_episode(*box, nullptr);
  trainer_run_episode(*box, nullptr);  // updates have started
  REQUIRE(box->total_updates > 0u);
  box->online.params[param_count(box->online.arch) - 1] = std::numeric_limits<float>::infinity();
  StepEvents events;
  while (!events.diverged && !events.episode_ended) events = trainer_step(*box, nullptr);
  REQUIRE(events.diverged);
  CHECK_FALSE(events.episode_ended);  // found within the episode, not at its end
}

TEST_CASE("the episode's mean loss: 0 before updates, then finite and positive; it moves no golden hash") {
  TrainerConfig c = golden_config(3);
  TrainerBox box(c);
  std::vector<EpisodeRecord> episodes;
  TrainerSink sink;
  sink.context = &episodes;
  sink.on_episode = collect_episode;
  trainer_run(*box, &sink);
  REQUIRE(episodes.size() == c.total_episodes);
  CHECK(episodes[0].updates == 0u);
  CHECK(episodes[0].mean_loss == 0.0f);
  for (std::size_t k = 1; k < episodes.size(); ++k) {
    CHECK(episodes[k].updates > 0u);
    CHECK(std::isfinite(episodes[k].mean_loss));
    CHECK(episodes[k].mean_loss > 0.0f);
  }
  EpisodeRecord other = episodes[3];
  other.mean_loss = 123.0f;
  Hasher a, b;
  hash_episode(a, episodes[3]);
  hash_episode(b, other);
  CHECK(a.state == b.state);
}
