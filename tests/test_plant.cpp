// The plant table: every built-in plant keeps the promises of its
// description (sizes, box, reward range, horizon, valid states), and the
// pendulum's entry is the pendulum's own functions bit for bit.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>
#include <string>

#include "nasdqn/arch.h"
#include "nasdqn/plant.h"
#include "nasdqn/search_space.h"
#include "nasdqn/trainer.h"

using namespace nasdqn;

namespace {
std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

PlantConfig plant_of(int kind) {
  PlantConfig c;
  c.kind = static_cast<PlantKind>(kind);
  return c;
}
}  // namespace

TEST_CASE("every plant's name maps back to it; unknown names and kinds are refused") {
  for (int k = 0; k < kPlantKindCount; ++k) {
    const PlantKind kind = static_cast<PlantKind>(k);
    PlantKind back = static_cast<PlantKind>(99);
    REQUIRE(plant_from_name(plant_name(kind), &back));
    CHECK(back == kind);
    CHECK(std::string(plant_spec(plant_of(k)).name) == plant_name(kind));
  }
  PlantKind untouched = PlantKind::kPendulum;
  CHECK_FALSE(plant_from_name("pendulumx", &untouched));
  CHECK_FALSE(plant_from_name("", &untouched));
  CHECK_FALSE(plant_from_name(nullptr, &untouched));
  CHECK(std::string(plant_name(static_cast<PlantKind>(kPlantKindCount))) == "unknown");
  const Status s = plant_validate(plant_of(kPlantKindCount));
  CHECK(s.code == StatusCode::kInvalidArgument);
  CHECK(std::string(s.message).find("plant") != std::string::npos);
  TrainerConfig c;
  c.plant.kind = static_cast<PlantKind>(kPlantKindCount);
  CHECK(trainer_config_validate(c).code == StatusCode::kInvalidArgument);
}

TEST_CASE("every plant keeps its description: sizes, box, rewards, horizon, valid states") {
  for (int k = 0; k < kSimulatedPlantCount; ++k) {
    const PlantConfig plant = plant_of(k);
    CAPTURE(plant_name(plant.kind));
    REQUIRE(plant_validate(plant).ok());
    const PlantSpec spec = plant_spec(plant);
    REQUIRE(spec.observation_size >= 1u);
    REQUIRE(spec.observation_size <= kMaxObservationSize);
    REQUIRE(spec.action_count >= 2u);
    REQUIRE(spec.action_count <= kMaxActionCount);
    REQUIRE(spec.state_size >= 1u);
    REQUIRE(spec.state_size <= kMaxPlantStateSize);
    CHECK(spec.safe_action < spec.action_count);
    CHECK(spec.reward_min <= spec.reward_max);
    REQUIRE(spec.horizon >= 1u);
    for (std::uint32_t d = 0; d < spec.observation_size; ++d) CHECK(spec.observation_low[d] < spec.observation_high[d]);

    Rng rng = rng_from_seed(7u + static_cast<std::uint64_t>(k));
    for (int episode = 0; episode < 20; ++episode) {
      PlantState s = plant_reset(plant, rng);
      CHECK(s.t == 0u);
      CHECK(plant_check_state(plant, s).ok());
      float obs[kMaxObservationSize];
      plant_observe(plant, s, obs);
      std::uint32_t steps = 0;
      for (bool over = false; !over;) {
        for (std::uint32_t d = 0; d < spec.observation_size; ++d) {
          CHECK(obs[d] >= spec.observation_low[d]);
          CHECK(obs[d] <= spec.observation_high[d]);
        }
        const PlantStep out = plant_step(plant, &s, rng_below(rng, spec.action_count));
        steps += 1u;
        CHECK(out.reward >= spec.reward_min);
        CHECK(out.reward <= spec.reward_max);
        CHECK(out.truncated == (steps == spec.horizon && !out.terminated));
        CHECK(plant_check_state(plant, s).ok());
        std::memcpy(obs, out.observation, sizeof obs);
        over = out.terminated || out.truncated;
      }
      CHECK(steps <= spec.horizon);
      CHECK(s.t == steps);
    }
    PlantState bad = plant_reset(plant, rng);
    bad.x[0] = std::numeric_limits<float>::quiet_NaN();
    CHECK_FALSE(plant_check_state(plant, bad).ok());
    bad = plant_reset(plant, rng);
    bad.t = spec.horizon + 1u;
    CHECK_FALSE(plant_check_state(plant, bad).ok());
  }
}

TEST_CASE("the pendulum's entry is the pendulum: reset, observe and step bit for bit, horizon truncates") {
  PendulumConfig env;
  env.horizon = 30;
  env.init_theta = 3.0f;
  env.init_omega = 4.0f;
  const PlantConfig plant = pendulum_plant(env);
  const PlantSpec spec = plant_spec(plant);
  CHECK(spec.observation_size == 3u);
  CHECK(spec.action_count == 3u);
  CHECK(spec.state_size == 2u);
  CHECK(spec.safe_action == 1u);  // zero torque
  CHECK(spec.observation_high[2] == env.max_speed);
  CHECK(spec.observation_low[0] == -1.0f);
  CHECK(spec.reward_max == 1.0f);
  CHECK(spec.horizon == 30u);
  Rng a = rng_from_seed(3), b = rng_from_seed(3);
  for (int episode = 0; episode < 5; ++episode) {
    PendulumState p = pendulum_reset(env, a);
    PlantState s = plant_reset(plant, b);
    CHECK(bits(s.x[0]) == bits(p.theta));
    CHECK(bits(s.x[1]) == bits(p.omega));
    for (std::uint32_t t = 0; t < env.horizon; ++t) {
      const std::uint32_t action = rng_below(a, 3);
      CHECK(rng_below(b, 3) == action);
      const PendulumStep want = pendulum_step_unchecked(env, &p, action);
      const PlantStep got = plant_step(plant, &s, action);
      for (int d = 0; d < 3; ++d) CHECK(bits(got.observation[d]) == bits(want.observation[d]));
      CHECK(bits(got.reward) == bits(want.reward));
      CHECK_FALSE(got.terminated);
      CHECK(got.truncated == want.done);
      CHECK(s.t == p.t);
    }
  }
  // The synthetic states: theta then omega from the box, observed.
  const ProbeBox box{0.5f, 1.0f};
  Rng c = rng_from_seed(9), d = rng_from_seed(9);
  float got[3];
  plant_synthetic_observation(plant, box, c, got);
  PendulumState p;
  p.theta = rng_uniform(d, -0.5f, 0.5f);
  p.omega = rng_uniform(d, -1.0f, 1.0f);
  float want[3];
  pendulum_observe(p, want);
  for (int k = 0; k < 3; ++k) CHECK(bits(got[k]) == bits(want[k]));
  PlantState fast = plant_reset(plant, c);
  fast.x[1] = env.max_speed * 1.5f;
  CHECK(plant_check_state(plant, fast).code == StatusCode::kInvalidArgument);
}

TEST_CASE("a shape's sizes are checked: 1..8 inputs and outputs; same_shape ignores them, == does not") {
  for (const std::uint32_t n : {0u, kMaxObservationSize + 1u}) {
    CHECK(arch_validate(arch_for_sizes(ArchConfig{2, 8, Activation::kRelu}, n, 2)).code ==
          StatusCode::kInvalidArgument);
    CHECK(arch_validate(arch_for_sizes(ArchConfig{2, 8, Activation::kRelu}, 3, n)).code ==
          StatusCode::kInvalidArgument);
  }
  const ArchConfig pendulum{2, 8, Activation::kRelu};
  const ArchConfig cart = arch_for_sizes(pendulum, 4, 2);
  CHECK(arch_validate(cart).ok());
  CHECK(same_shape(pendulum, cart));
  CHECK(pendulum != cart);
  CHECK(param_count(cart) == (4u * 8u + 8u) + (8u * 8u + 8u) + (8u * 2u + 2u));
  SearchSpace twice;
  twice.configs[0] = pendulum;
  twice.configs[1] = cart;
  twice.size = 2;
  CHECK(search_space_validate(twice).code == StatusCode::kInvalidArgument);  // the same shape twice
  CHECK(search_space_find(twice, arch_for_sizes(pendulum, 6, 3)) == 0);
}
