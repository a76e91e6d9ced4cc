// A plant outside the library (nasdqn/external_plant.h): its description is
// validated like any configuration, a trainer on it driven by act / tell
// learns exactly what the same plant built in teaches, what needs a
// simulator refuses it by name, and its policies keep its box and safe
// action.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/crc32.h"
#include "nasdqn/golden.h"
#include "nasdqn/policy.h"
#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {
constexpr float kLargest = std::numeric_limits<float>::max();

// CartPole-v1 as a plant outside the library would describe itself: the
// built-in plant's sizes, box, safe action, rewards and horizon, and the
// box its synthetic states are drawn from.
ExternalPlantConfig cartpole_description(const CartPoleConfig& c) {
  ExternalPlantConfig e;
  e.observation_size = 4;
  e.action_count = 2;
  const float low[4] = {-2.0f * c.x_threshold, -kLargest, -2.0f * c.theta_threshold, -kLargest};
  const float probe[4] = {c.x_threshold, c.probe_speed, c.theta_threshold, c.probe_speed};
  for (int d = 0; d < 4; ++d) {
    e.low[d] = low[d];
    e.high[d] = -low[d];
    e.probe_low[d] = -probe[d];
    e.probe_high[d] = probe[d];
  }
  e.safe_action = 0;
  e.reward_min = 1.0f;
  e.reward_max = 1.0f;
  e.horizon = c.horizon;
  return e;
}

TrainerConfig external_cartpole(std::uint32_t golden_agent) {
  TrainerConfig c = golden_config(golden_agent, PlantKind::kCartPole);
  c.plant.external = cartpole_description(c.plant.cartpole);
  c.plant.kind = PlantKind::kExternal;
  return c;
}

struct Returns {
  std::vector<float> returns;
  std::uint32_t decisions = 0;
};
void on_episode(void* context, const EpisodeRecord& r) { static_cast<Returns*>(context)->returns.push_back(r.episode_return); }
void on_decision(void* context, const DecisionRecord&) { static_cast<Returns*>(context)->decisions += 1u; }

// The integrator's loop: `plant` stepped outside the trainer until
// `episodes` are done, each started from `env` as trainer_step would start
// it from the trainer's environment stream.
void drive_until(Trainer& t, const PlantConfig& plant, Rng& env, std::uint32_t episodes, Returns* out) {
  TrainerSink sink;
  sink.context = out;
  sink.on_episode = on_episode;
  sink.on_decision = on_decision;
  const std::uint32_t n = plant_spec(plant).observation_size;
  while (t.episodes_done < episodes && !trainer_finished(t) && !trainer_diverged(t)) {
    PlantState state = plant_reset(plant, env);
    float observation[kMaxObservationSize] = {};
    plant_observe(plant, state, observation);
    for (bool over = false; !over;) {
      std::uint32_t action = 0;
      REQUIRE(trainer_act(t, observation, n, &action).ok());
      const PlantStep step = plant_step(plant, &state, action);
      StepEvents events;
      REQUIRE(trainer_tell(t, step.reward, step.observation, n, step.terminated, step.truncated, &sink, &events).ok());
      std::memcpy(observation, step.observation, sizeof observation);
      over = events.episode_ended || events.diverged;
    }
  }
}

// The whole run from the trainer's own environment stream.
void drive(Trainer& t, const PlantConfig& plant, Returns* out) {
  Rng env = rng_for_stream(t.config.seed, RngStream::kEnvironment);
  drive_until(t, plant, env, t.config.total_episodes, out);
}

std::vector<float> params_of(const MlpView& net) {
  return std::vector<float>(net.params, net.params + param_count(net.arch));
}
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
}  // namespace

TEST_CASE("external plant: its description is validated, each bad value by name") {
  PlantConfig p;
  p.kind = PlantKind::kExternal;
  REQUIRE(plant_validate(p).ok());  // the defaults: one unbounded observation, two actions
  const auto refused = [](PlantConfig c, const char* words) {
    const Status s = plant_validate(c);
    CAPTURE(s.message);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(words) != std::string::npos);
    TrainerConfig t;
    t.plant = c;
    CHECK_FALSE(trainer_config_validate(t).ok());
  };
  PlantConfig c = p;
  c.external.observation_size = 0;
  refused(c, "external.observations");
  c.external.observation_size = 9;
  refused(c, "external.observations");
  c = p;
  c.external.action_count = 1;
  refused(c, "external.actions");
  c.external.action_count = 9;
  refused(c, "external.actions");
  c = p;
  c.external.low[0] = c.external.high[0];
  refused(c, "below external.high");
  c = p;
  c.external.high[0] = std::numeric_limits<float>::infinity();
  refused(c, "external.low and external.high");
  c = p;
  c.external.low[1] = -1.0f;  // beyond observation_size: must be 0
  refused(c, "external.low and external.high");
  c = p;
  c.external.probe_low[0] = std::numeric_limits<float>::quiet_NaN();
  refused(c, "external.probe_low");
  c = p;
  c.external.probe_low[0] = -kLargest;
  c.external.probe_high[0] = kLargest;
  refused(c, "finite width");
  c = p;
  c.external.safe_action = 2;
  refused(c, "external.safe_action");
  c = p;
  c.external.reward_min = 2.0f;
  refused(c, "reward_min must be <=");
  c = p;
  c.external.reward_max = std::numeric_limits<float>::infinity();
  refused(c, "external.reward_max");
  c = p;
  c.external.horizon = 0;
  refused(c, "external.horizon");

  // The library holds no state of it: a reset is the empty state, a step
  // (which no valid trainer takes) an ended episode, never a loop.
  Rng rng = rng_from_seed(5);
  const Rng before = rng;
  PlantState state = plant_reset(p, rng);
  CHECK(std::memcmp(&rng, &before, sizeof rng) == 0);  // draws nothing
  CHECK(state.t == 0u);
  CHECK(plant_check_state(p, state).ok());
  float observation[kMaxObservationSize] = {9.0f};
  plant_observe(p, state, observation);
  CHECK(observation[0] == 0.0f);
  const PlantStep step = plant_step(p, &state, 1);
  CHECK(step.terminated);
  CHECK_FALSE(step.truncated);
  CHECK(step.reward == 0.0f);
  PlantState later;
  later.t = 3;
  CHECK(plant_check_state(p, later).code == StatusCode::kInvalidArgument);

  const PlantSpec spec = plant_spec(p);
  CHECK(std::string(spec.name) == "external");
  CHECK(std::string(spec.observation_names) == "o0");
  CHECK(spec.state_size == 0u);
  CHECK_FALSE(plant_simulated(p));
  for (int k = 0; k < kSimulatedPlantCount; ++k) {
    PlantConfig b;
    b.kind = static_cast<PlantKind>(k);
    CHECK(plant_simulated(b));
  }
}

TEST_CASE("external plant: act / tell on a described CartPole learns the built-in CartPole's bits") {
  // nas, random, the three fixed networks and nas-fp: every agent that
  // needs no simulator.
  for (const std::uint32_t agent : {0u, 1u, 2u, 3u, 4u, 5u}) {
    CAPTURE(golden_agent_name(agent));
    TrainerBox built_in(golden_config(agent, PlantKind::kCartPole));
    Returns stepped;
    TrainerSink sink;
    sink.context = &stepped;
    sink.on_episode = on_episode;
    sink.on_decision = on_decision;
    trainer_run(*built_in, &sink);

    TrainerBox outside(external_cartpole(agent));
    Returns told;
    drive(*outside, built_in->config.plant, &told);

    REQUIRE(told.returns.size() == stepped.returns.size());
    CHECK(std::memcmp(told.returns.data(), stepped.returns.data(), told.returns.size() * sizeof(float)) == 0);
    CHECK(told.decisions == stepped.decisions);
    CHECK(outside->total_steps == built_in->total_steps);
    CHECK(outside->switches == built_in->switches);
    CHECK(outside->current == built_in->current);
    CHECK(same_bits(params_of(outside->online), params_of(built_in->online)));
    CHECK(same_bits(params_of(outside->target), params_of(built_in->target)));
    CHECK(same_bits(params_of(trainer_trained_network(*outside)), params_of(trainer_trained_network(*built_in))));
  }
}

TEST_CASE("external plant: trainer_step does nothing, grow and race refuse it, and say why") {
  TrainerBox box(external_cartpole(0));
  Trainer& t = *box;
  CHECK_FALSE(trainer_step(t, nullptr).episode_ended);
  trainer_run(t, nullptr);  // returns at once instead of looping
  trainer_run_episode(t, nullptr);
  CHECK(t.total_steps == 0u);
  CHECK(t.episodes_done == 0u);
  for (const std::uint32_t agent : {6u, 7u, 8u}) {  // grow, race, random-race
    CAPTURE(golden_agent_name(agent));
    const Status s = trainer_config_validate(external_cartpole(agent));
    CHECK(s.code == StatusCode::kInvalidArgument);
    CHECK(std::string(s.message).find("an external plant has none") != std::string::npos);
  }
}

TEST_CASE("external plant: a checkpoint at an episode's end resumes to the same bits") {
  const TrainerConfig config = external_cartpole(0);
  TrainerBox straight(config);
  Returns all;
  drive(*straight, golden_config(0, PlantKind::kCartPole).plant, &all);

  // Three episodes, a checkpoint, the rest in a fresh trainer. The plant's
  // own stream resumes where it was: three starts drawn.
  TrainerBox first(config);
  const PlantConfig cartpole = golden_config(0, PlantKind::kCartPole).plant;
  Rng env = rng_for_stream(config.seed, RngStream::kEnvironment);
  Returns first_part;
  drive_until(*first, cartpole, env, 3u, &first_part);
  REQUIRE(first->episodes_done == 3u);
  std::vector<std::uint8_t> bytes(checkpoint_size(*first));
  std::size_t written = 0;
  REQUIRE(checkpoint_save(*first, bytes.data(), bytes.size(), &written).ok());
  TrainerBox resumed(config);
  REQUIRE(checkpoint_load(*resumed, bytes.data(), written).ok());
  // The rest of the run, with the plant's stream past its first three starts.
  Returns rest;
  drive_until(*resumed, cartpole, env, config.total_episodes, &rest);
  REQUIRE(trainer_finished(*resumed));
  CHECK(same_bits(params_of(resumed->online), params_of(straight->online)));
  CHECK(resumed->total_steps == straight->total_steps);
}

TEST_CASE("external plant: its policy keeps the box and the safe action, and cannot be evaluated here") {
  TrainerConfig config = external_cartpole(3);
  config.plant.external.safe_action = 1;  // not action 0, so that the blob must carry it
  TrainerBox box(config);
  const MlpView net = trainer_trained_network(*box);
  std::vector<std::uint8_t> blob(policy_blob_size(net.arch));
  std::size_t written = 0;
  REQUIRE(policy_blob_save(net, blob.data(), blob.size(), &written, config.plant).ok());
  CHECK(blob[17] == (static_cast<std::uint8_t>(PlantKind::kExternal) | (1u << 4)));
  PlantKind kind = PlantKind::kPendulum;
  REQUIRE(policy_blob_plant(blob.data(), blob.size(), &kind).ok());
  CHECK(kind == PlantKind::kExternal);
  std::vector<float> storage(policy_storage_bytes(net.arch) / sizeof(float));
  Policy policy;
  REQUIRE(policy_init_from_blob(&policy, blob.data(), blob.size(), storage.data(), storage.size() * sizeof(float)).ok());
  CHECK(policy_safe_action(policy) == 1u);
  // Outside the box (|x| beyond 4.8 m + tolerance): refused, the safe action.
  const float outside_box[4] = {10.0f, 0.0f, 0.0f, 0.0f};
  std::uint32_t action = 7;
  CHECK(policy_act_checked(policy, outside_box, &action, nullptr).code == StatusCode::kInvalidObservation);
  CHECK(action == 1u);
  const float inside[4] = {0.1f, 1e30f, 0.0f, -1e30f};  // the velocities are unbounded
  CHECK(policy_act_checked(policy, inside, &action, nullptr).ok());
  // Saved again from the policy: the same bytes.
  std::vector<std::uint8_t> again(blob.size());
  REQUIRE(policy_save(policy, again.data(), again.size(), &written).ok());
  CHECK(again == blob);
  Rng rng = rng_from_seed(1);
  ReturnStats stats;
  const Status s = policy_evaluate(policy, config.plant, rng, 3, &stats);
  CHECK(s.code == StatusCode::kInvalidArgument);
  CHECK(std::string(s.message).find("external") != std::string::npos);

  // The plant byte's high bits are an external plant's only, and its safe
  // action must be one of its actions. The CRC is recomputed so that the
  // check reached is the plant byte's.
  const auto reframed = [](std::vector<std::uint8_t> b, std::uint8_t plant_byte) {
    b[17] = plant_byte;
    const std::uint32_t crc = crc32(b.data(), b.size() - 4u);
    for (int k = 0; k < 4; ++k) b[b.size() - 4u + k] = static_cast<std::uint8_t>(crc >> (8 * k));
    return b;
  };
  const std::vector<std::uint8_t> bad_safe = reframed(blob, static_cast<std::uint8_t>(4u | (2u << 4)));
  CHECK(policy_blob_plant(bad_safe.data(), bad_safe.size(), &kind).code == StatusCode::kCorruptData);
  TrainerBox built_in(golden_config(3, PlantKind::kCartPole));
  const MlpView cart_net = trainer_trained_network(*built_in);
  std::vector<std::uint8_t> cart(policy_blob_size(cart_net.arch));
  REQUIRE(policy_blob_save(cart_net, cart.data(), cart.size(), &written, built_in->config.plant).ok());
  CHECK(cart[17] == static_cast<std::uint8_t>(PlantKind::kCartPole));
  const std::vector<std::uint8_t> high_bits = reframed(cart, static_cast<std::uint8_t>(1u | (1u << 4)));
  CHECK(policy_blob_plant(high_bits.data(), high_bits.size(), &kind).code == StatusCode::kCorruptData);
}
