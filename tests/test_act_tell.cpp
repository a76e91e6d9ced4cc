// The learner asked and told: trainer_act / trainer_tell driven by a plant
// outside the trainer give trainer_step's bits, calls out of order or with
// bad values are refused and change nothing, and terminated and truncated
// ends reach the replay as the learner needs them.
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/hash.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The trainer's checkpoint bytes: "unchanged" means these are equal.
std::vector<std::uint8_t> state_bytes(const Trainer& t) {
  std::vector<std::uint8_t> out(checkpoint_size(t));
  std::size_t written = 0;
  REQUIRE(checkpoint_save(t, out.data(), out.size(), &written).ok());
  out.resize(written);
  return out;
}

// The fields an act writes, for the states in which no checkpoint is taken.
struct ActState {
  Rng explore;
  std::uint32_t pending;
  bool awaiting;
  float observation[kObservationSize];
  std::uint64_t steps;
  std::uint32_t replay_size;
};
ActState act_state(const Trainer& t) {
  ActState s{};
  s.explore = t.explore_rng;
  s.pending = t.pending_action;
  s.awaiting = t.awaiting_tell;
  std::memcpy(s.observation, t.observation, sizeof s.observation);
  s.steps = t.total_steps;
  s.replay_size = t.replay.size;
  return s;
}
bool same(const ActState& a, const ActState& b) {
  return std::memcmp(&a.explore, &b.explore, sizeof a.explore) == 0 && a.pending == b.pending &&
         a.awaiting == b.awaiting && std::memcmp(a.observation, b.observation, sizeof a.observation) == 0 &&
         a.steps == b.steps && a.replay_size == b.replay_size;
}

TrainerConfig small_config() {
  TrainerConfig c = golden_config(3);  // medium, fixed
  c.total_episodes = 2;
  return c;
}
}  // namespace

TEST_CASE("act / tell with the plant outside the trainer gives trainer_step's bits for every golden agent") {
  // Outside Release builds (-O0, the sanitizers, the emulated targets) the
  // light form keeps nas, grow and race: the code path is the same on every
  // target, and test_golden checks the step's bits there.
  const char* sweep = std::getenv("NASDQN_ACT_TELL_SWEEP");
  const bool light = sweep != nullptr && std::string(sweep) == "light";
  const std::size_t bytes = golden_storage_bytes();
  auto block = nasdqn_test::aligned_block(bytes);
  for (int p = 0; p < kSimulatedPlantCount; ++p) {
    const PlantKind plant = static_cast<PlantKind>(p);
    for (std::uint32_t a = 0; a < kGoldenAgentCount; ++a) {
      if (light && a != 0u && a != 6u && a != 7u) continue;
      CAPTURE(plant_name(plant));
      CAPTURE(golden_agent_name(a));
      GoldenAgentResult stepped, told;
      REQUIRE(golden_run_agent(a, block.get(), bytes, &stepped, GoldenDriver::kStep, plant).ok());
      REQUIRE(golden_run_agent(a, block.get(), bytes, &told, GoldenDriver::kActTell, plant).ok());
      CHECK(told.episodes_hash == stepped.episodes_hash);
      CHECK(told.decisions_hash == stepped.decisions_hash);
      CHECK(told.weights_hash == stepped.weights_hash);
      CHECK(told.hash == stepped.hash);
    }
  }
}

TEST_CASE("a cartpole trainer takes 4 observations: 3 (a pendulum's) or 5 are refused") {
  TrainerBox box(golden_config(3, PlantKind::kCartPole));
  Trainer& t = *box;
  const float four[4] = {0.01f, 0.0f, -0.02f, 0.0f};
  std::uint32_t action = 9;
  CHECK(trainer_act(t, four, 3, &action).code == StatusCode::kInvalidArgument);
  CHECK(trainer_act(t, four, 5, &action).code == StatusCode::kInvalidArgument);
  CHECK(action == 9u);
  REQUIRE(trainer_act(t, four, 4, &action).ok());
  CHECK(action < 2u);
  CHECK(trainer_tell(t, 1.0f, four, 3, false, false, nullptr, nullptr).code == StatusCode::kInvalidArgument);
  REQUIRE(trainer_tell(t, 1.0f, four, 4, true, false, nullptr, nullptr).ok());
  CHECK(replay_at(t.replay, 0).end == TransitionEnd::kTerminated);
  CHECK(t.episodes_done == 1u);
}

TEST_CASE("a tell without an act and an act twice are refused and change nothing") {
  TrainerBox box(small_config());
  Trainer& t = *box;
  const std::vector<std::uint8_t> before = state_bytes(t);
  const float obs[kObservationSize] = {1.0f, 0.0f, 0.0f};
  StepEvents events;
  events.episode_ended = true;
  const Status tell_first = trainer_tell(t, 1.0f, obs, kObservationSize, false, false, nullptr, &events);
  CHECK(tell_first.code == StatusCode::kFailedPrecondition);
  CHECK(std::string(tell_first.message).find("without a trainer_act") != std::string::npos);
  CHECK_FALSE(events.episode_ended);
  CHECK(state_bytes(t) == before);

  std::uint32_t action = 99;
  REQUIRE(trainer_act(t, obs, kObservationSize, &action).ok());
  CHECK(action < static_cast<std::uint32_t>(kActionCount));
  const ActState acted = act_state(t);
  std::uint32_t again = 99;
  const Status twice = trainer_act(t, obs, kObservationSize, &again);
  CHECK(twice.code == StatusCode::kFailedPrecondition);
  CHECK(std::string(twice.message).find("twice") != std::string::npos);
  CHECK(again == 99u);
  CHECK(same(act_state(t), acted));

  // trainer_step does not step over the caller's pending action, and no
  // checkpoint is taken between an act and its tell.
  const StepEvents stepped = trainer_step(t, nullptr);
  CHECK_FALSE(stepped.episode_ended);
  CHECK(same(act_state(t), acted));
  std::vector<std::uint8_t> buffer(checkpoint_size(t));
  std::size_t written = 0;
  CHECK(checkpoint_save(t, buffer.data(), buffer.size(), &written).code == StatusCode::kFailedPrecondition);
  REQUIRE(trainer_tell(t, 1.0f, obs, kObservationSize, false, false, nullptr, nullptr).ok());
  CHECK(t.total_steps == 1u);
  CHECK(state_bytes(t).size() > buffer.size());  // the replay holds one transition more
}

TEST_CASE("bad observations, rewards and pointers are refused with the trainer unchanged") {
  TrainerBox box(small_config());
  Trainer& t = *box;
  const float good[kObservationSize] = {1.0f, 0.0f, 0.0f};
  const float nan_obs[kObservationSize] = {1.0f, kNaN, 0.0f};
  const float inf_obs[kObservationSize] = {std::numeric_limits<float>::infinity(), 0.0f, 0.0f};
  const std::vector<std::uint8_t> fresh = state_bytes(t);
  std::uint32_t action = 0;
  CHECK(trainer_act(t, nan_obs, kObservationSize, &action).code == StatusCode::kNonFinite);
  CHECK(trainer_act(t, inf_obs, kObservationSize, &action).code == StatusCode::kNonFinite);
  CHECK(trainer_act(t, good, kObservationSize - 1u, &action).code == StatusCode::kInvalidArgument);
  CHECK(trainer_act(t, good, kObservationSize + 1u, &action).code == StatusCode::kInvalidArgument);
  CHECK(trainer_act(t, nullptr, kObservationSize, &action).code == StatusCode::kInvalidArgument);
  CHECK(trainer_act(t, good, kObservationSize, nullptr).code == StatusCode::kInvalidArgument);
  CHECK(state_bytes(t) == fresh);

  REQUIRE(trainer_act(t, good, kObservationSize, &action).ok());
  const ActState acted = act_state(t);
  CHECK(trainer_tell(t, 0.5f, nan_obs, kObservationSize, false, false, nullptr, nullptr).code ==
        StatusCode::kNonFinite);
  CHECK(trainer_tell(t, kNaN, good, kObservationSize, false, false, nullptr, nullptr).code ==
        StatusCode::kNonFinite);
  CHECK(trainer_tell(t, std::numeric_limits<float>::infinity(), good, kObservationSize, false, false, nullptr,
                     nullptr)
            .code == StatusCode::kNonFinite);
  CHECK(trainer_tell(t, 0.5f, good, 2u, false, false, nullptr, nullptr).code == StatusCode::kInvalidArgument);
  CHECK(trainer_tell(t, 0.5f, nullptr, kObservationSize, false, false, nullptr, nullptr).code ==
        StatusCode::kInvalidArgument);
  CHECK(same(act_state(t), acted));
  REQUIRE(trainer_tell(t, 0.5f, good, kObservationSize, false, false, nullptr, nullptr).ok());
  CHECK(t.total_steps == 1u);
  CHECK(t.replay.size == 1u);
}

TEST_CASE("refused calls interleaved into an act / tell run lose nothing: the golden bits still come out") {
  // The medium network's golden run driven by hand, with a refused call
  // before every act and every tell.
  const TrainerConfig config = golden_config(3);
  GoldenAgentResult want;
  {
    const std::size_t bytes = golden_storage_bytes();
    auto block = nasdqn_test::aligned_block(bytes);
    REQUIRE(golden_run_agent(3, block.get(), bytes, &want).ok());
  }
  TrainerBox box(config);
  Trainer& t = *box;
  Rng env_rng = rng_for_stream(config.seed, RngStream::kEnvironment);
  PendulumState plant;
  float obs[kObservationSize] = {};
  const float bad[kObservationSize] = {kNaN, 0.0f, 0.0f};
  bool in_episode = false;
  std::uint32_t refusals = 0;
  while (!trainer_finished(t)) {
    if (!in_episode) {
      plant = pendulum_reset(config.plant.pendulum, env_rng);
      pendulum_observe(plant, obs);
      in_episode = true;
    }
    std::uint32_t action = 0;
    refusals += trainer_tell(t, 0.0f, obs, kObservationSize, false, false, nullptr, nullptr).ok() ? 0u : 1u;
    refusals += trainer_act(t, bad, kObservationSize, &action).ok() ? 0u : 1u;
    REQUIRE(trainer_act(t, obs, kObservationSize, &action).ok());
    PendulumStep out;
    REQUIRE(pendulum_step(config.plant.pendulum, &plant, action, &out).ok());
    refusals += trainer_tell(t, out.reward, bad, kObservationSize, false, out.done, nullptr, nullptr).ok() ? 0u : 1u;
    StepEvents events;
    REQUIRE(trainer_tell(t, out.reward, out.observation, kObservationSize, false, out.done, nullptr, &events).ok());
    std::memcpy(obs, out.observation, sizeof obs);
    if (events.episode_ended) in_episode = false;
  }
  CHECK(refusals == 3u * config.total_episodes * config.plant.pendulum.horizon);
  Hasher weights;
  hash_mlp(weights, t.online);
  hash_mlp(weights, t.target);
  CHECK(weights.state == want.weights_hash);

  std::uint32_t action = 0;
  const Status after = trainer_act(t, obs, kObservationSize, &action);
  CHECK(after.code == StatusCode::kFailedPrecondition);
  CHECK(std::string(after.message).find("all its episodes") != std::string::npos);
}

TEST_CASE("the replay keeps terminated and truncated apart; only truncated bootstraps, with the option") {
  for (const bool bootstrap : {false, true}) {
    CAPTURE(bootstrap);
    TrainerConfig c = small_config();
    c.dqn.bootstrap_on_time_limit = bootstrap;
    TrainerBox box(c);
    Trainer& t = *box;
    const float obs[kObservationSize] = {1.0f, 0.0f, 0.0f};
    struct End {
      bool terminated, truncated;
      TransitionEnd stored;
    };
    const End ends[] = {{false, false, TransitionEnd::kContinues},
                        {true, false, TransitionEnd::kTerminated},
                        {false, true, TransitionEnd::kTruncated},
                        {true, true, TransitionEnd::kTerminated}};
    std::uint32_t episodes = 0;
    for (const End& e : ends) {
      CAPTURE(e.terminated);
      CAPTURE(e.truncated);
      if (trainer_finished(t)) break;
      std::uint32_t action = 0;
      REQUIRE(trainer_act(t, obs, kObservationSize, &action).ok());
      StepEvents events;
      REQUIRE(trainer_tell(t, 1.0f, obs, kObservationSize, e.terminated, e.truncated, nullptr, &events).ok());
      const TransitionView last = replay_at(t.replay, t.replay.size - 1u);
      CHECK(last.end == e.stored);
      CHECK(transition_bootstraps(last.end, bootstrap) == (!e.terminated && (!e.truncated || bootstrap)));
      CHECK(events.episode_ended == (e.terminated || e.truncated));
      if (events.episode_ended) {
        episodes += 1u;
        CHECK(t.episodes_done == episodes);
        CHECK(t.episode_step == 0u);
      }
    }
  }
}

TEST_CASE("an act before trainer_init is refused") {
  static Trainer t;  // zero-initialised, never initialised
  const float obs[kObservationSize] = {1.0f, 0.0f, 0.0f};
  std::uint32_t action = 0;
  CHECK(trainer_act(t, obs, kObservationSize, &action).code == StatusCode::kFailedPrecondition);
  CHECK(trainer_tell(t, 0.0f, obs, kObservationSize, false, false, nullptr, nullptr).code ==
        StatusCode::kFailedPrecondition);
}
