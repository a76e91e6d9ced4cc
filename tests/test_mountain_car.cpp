// MountainCar-v0 against its own float64 reference: Gymnasium's step
// (gymnasium/envs/classic_control/mountain_car.py) written out here in
// double with the C library's cos, stepped beside the library's float plant.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "nasdqn/plant.h"

using namespace nasdqn;

namespace {

struct State64 {
  double position, velocity;
};

// Gymnasium's step, in its order of operations, in float64 (np.clip, then
// the inelastic left wall).
State64 gymnasium_step(State64 s, int action, bool* terminated) {
  const double min_position = -1.2, max_position = 0.6, max_speed = 0.07, goal_position = 0.5, goal_velocity = 0;
  const double force = 0.001, gravity = 0.0025;
  s.velocity += (action - 1) * force + std::cos(3 * s.position) * (-gravity);
  s.velocity = s.velocity < -max_speed ? -max_speed : (s.velocity > max_speed ? max_speed : s.velocity);
  s.position += s.velocity;
  s.position = s.position < min_position ? min_position : (s.position > max_position ? max_position : s.position);
  if (s.position == min_position && s.velocity < 0) s.velocity = 0;
  *terminated = s.position >= goal_position && s.velocity >= goal_velocity;
  return s;
}

double larger(double a, double b) { return b > a ? b : a; }

double difference(const PlantState& s, const State64& d) {
  return larger(std::fabs(s.x[0] - d.position), std::fabs(s.x[1] - d.velocity));
}

PlantConfig mountain_car() {
  PlantConfig p;
  p.kind = PlantKind::kMountainCar;
  return p;
}

// The action sequences: always right, always left, none, alternating in
// blocks of 20, uniform draws, and a push along the float64 trajectory's
// velocity (which pumps energy in and reaches the flag), each given to
// both plants alike.
std::uint32_t action_of(int sequence, std::uint32_t t, Rng& rng, const State64& reference) {
  switch (sequence) {
    case 0: return 2u;
    case 1: return 0u;
    case 2: return 1u;
    case 3: return (t / 20u) % 2u == 0u ? 0u : 2u;
    case 4: return rng_below(rng, 3);
    default: return reference.velocity >= 0.0 ? 2u : 0u;
  }
}

}  // namespace

TEST_CASE("mountaincar's description: 2 observations, 3 actions, reward -1, 200 steps, Gymnasium's box") {
  const PlantSpec spec = plant_spec(mountain_car());
  CHECK(std::string(spec.name) == "mountaincar");
  CHECK(std::string(spec.observation_names) == "position,velocity");
  CHECK(spec.observation_size == 2u);
  CHECK(spec.action_count == 3u);
  CHECK(spec.state_size == 2u);
  CHECK(spec.horizon == 200u);
  CHECK(spec.reward_min == -1.0f);
  CHECK(spec.reward_max == -1.0f);
  CHECK(spec.safe_action == 1u);
  CHECK(spec.observation_low[0] == -1.2f);
  CHECK(spec.observation_high[0] == 0.6f);
  CHECK(spec.observation_high[1] == 0.07f);
  CHECK(spec.solved_return == -110.0f);
  CHECK(std::string(spec.gymnasium_id) == "MountainCar-v0");
  PlantKind kind = PlantKind::kPendulum;
  REQUIRE(plant_from_name("mountaincar", &kind));
  CHECK(kind == PlantKind::kMountainCar);
}

TEST_CASE("one mountaincar step from any state matches Gymnasium's float64 step to float rounding") {
  const PlantConfig p = mountain_car();
  Rng rng = rng_from_seed(21);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    PlantState s;
    s.x[0] = rng_uniform(rng, -1.2f, 0.5f);
    s.x[1] = rng_uniform(rng, -0.07f, 0.07f);
    const State64 d{s.x[0], s.x[1]};
    const std::uint32_t action = rng_below(rng, 3);
    const PlantStep out = plant_step(p, &s, action);
    bool terminated = false;
    const State64 e = gymnasium_step(d, static_cast<int>(action), &terminated);
    worst = larger(worst, difference(s, e));
    // Away from the flag's edge the rule agrees exactly.
    if (std::fabs(e.position - 0.5) > 1e-5) CHECK(out.terminated == terminated);
  }
  CHECK(worst < 1e-7);
}

TEST_CASE("200 mountaincar steps of fixed action sequences from several starts stay within 1e-4 of float64") {
  const PlantConfig p = mountain_car();
  Rng starts = rng_from_seed(5);
  double worst = 0.0;
  int reached = 0;
  for (int start = 0; start < 4; ++start) {
    const PlantState first = plant_reset(p, starts);
    for (int sequence = 0; sequence < 6; ++sequence) {
      CAPTURE(start);
      CAPTURE(sequence);
      PlantState s = first;
      State64 d{first.x[0], first.x[1]};
      Rng actions = rng_from_seed(300u + static_cast<std::uint64_t>(sequence));
      bool ended = false;
      for (std::uint32_t t = 0; t < 200 && !ended; ++t) {
        const std::uint32_t a = action_of(sequence, t, actions, d);
        const PlantStep out = plant_step(p, &s, a);
        bool terminated = false;
        d = gymnasium_step(d, static_cast<int>(a), &terminated);
        worst = larger(worst, difference(s, d));
        CHECK(out.reward == -1.0f);
        CHECK(out.terminated == terminated);
        CHECK(out.truncated == (!terminated && t + 1u == 200u));
        ended = out.terminated || out.truncated;
        reached += out.terminated ? 1 : 0;
      }
      CHECK(ended);
    }
  }
  CHECK(worst < 1e-4);
  CHECK(reached >= 4);  // the pumping sequence reaches the flag from every start
  char line[96];
  std::snprintf(line, sizeof line, "largest difference over the episodes: %.3g (%d reached the flag)", worst, reached);
  MESSAGE(line);
}

TEST_CASE("mountaincar starts at rest in [-0.6, -0.4] and stops at the left wall") {
  const PlantConfig p = mountain_car();
  Rng rng = rng_from_seed(9);
  for (int k = 0; k < 1000; ++k) {
    const PlantState s = plant_reset(p, rng);
    CHECK(s.x[0] >= -0.6f);
    CHECK(s.x[0] <= -0.4f);
    CHECK(s.x[1] == 0.0f);
    CHECK(s.t == 0u);
  }
  PlantState s;
  s.x[0] = -1.19f;
  s.x[1] = -0.05f;
  const PlantStep out = plant_step(p, &s, 0);
  CHECK(s.x[0] == -1.2f);
  CHECK(s.x[1] == 0.0f);
  CHECK(out.observation[0] == -1.2f);
  CHECK_FALSE(out.terminated);
}

TEST_CASE("every invalid MountainCar parameter is refused with its name; states outside the box are refused") {
  struct Case {
    void (*edit)(MountainCarConfig&);
    const char* name;
  };
  const Case cases[] = {
      {[](MountainCarConfig& c) { c.min_position = std::nanf(""); }, "mountaincar.min_position"},
      {[](MountainCarConfig& c) { c.max_position = -2.0f; }, "mountaincar.min_position must be below"},
      {[](MountainCarConfig& c) { c.max_speed = 0.0f; }, "mountaincar.max_speed"},
      {[](MountainCarConfig& c) { c.goal_position = 0.7f; }, "mountaincar.goal_position"},
      {[](MountainCarConfig& c) { c.goal_velocity = std::numeric_limits<float>::infinity(); }, "mountaincar.goal_velocity"},
      {[](MountainCarConfig& c) { c.force = -0.001f; }, "mountaincar.force"},
      {[](MountainCarConfig& c) { c.gravity = -1.0f; }, "mountaincar.gravity"},
      {[](MountainCarConfig& c) { c.init_low = -1.5f; }, "mountaincar.init_low"},
      {[](MountainCarConfig& c) { c.init_high = -0.7f; }, "mountaincar.init_high"},
      {[](MountainCarConfig& c) { c.horizon = 0; }, "mountaincar.horizon"},
  };
  for (const Case& k : cases) {
    CAPTURE(k.name);
    PlantConfig p = mountain_car();
    k.edit(p.mountain_car);
    const Status s = plant_validate(p);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(k.name) != std::string::npos);
  }
  const PlantConfig p = mountain_car();
  PlantState s;
  s.x[0] = 0.7f;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
  s.x[0] = 0.0f;
  s.x[1] = -0.08f;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
  s.x[1] = std::nanf("");
  CHECK(plant_check_state(p, s).code == StatusCode::kNonFinite);
  s.x[1] = 0.0f;
  s.t = 201;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
  s.t = 200;
  CHECK(plant_check_state(p, s).ok());
}
