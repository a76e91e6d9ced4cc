// CartPole-v1 against its own float64 reference: Gymnasium's equations
// (gymnasium/envs/classic_control/cartpole.py) written out here in double
// with the C library's cos and sin, stepped beside the library's float plant.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "nasdqn/plant.h"

using namespace nasdqn;

namespace {

struct State64 {
  double x, x_dot, theta, theta_dot;
};

// Gymnasium's step, in its order of operations, in float64.
State64 gymnasium_step(State64 s, int action, bool semi_implicit) {
  const double gravity = 9.8, masscart = 1.0, masspole = 0.1, length = 0.5, force_mag = 10.0, tau = 0.02;
  const double total_mass = masspole + masscart;
  const double polemass_length = masspole * length;
  const double force = action == 1 ? force_mag : -force_mag;
  const double costheta = std::cos(s.theta);
  const double sintheta = std::sin(s.theta);
  const double temp = (force + polemass_length * (s.theta_dot * s.theta_dot) * sintheta) / total_mass;
  const double thetaacc =
      (gravity * sintheta - costheta * temp) / (length * (4.0 / 3.0 - masspole * (costheta * costheta) / total_mass));
  const double xacc = temp - polemass_length * thetaacc * costheta / total_mass;
  if (!semi_implicit) {
    s.x = s.x + tau * s.x_dot;
    s.x_dot = s.x_dot + tau * xacc;
    s.theta = s.theta + tau * s.theta_dot;
    s.theta_dot = s.theta_dot + tau * thetaacc;
  } else {
    s.x_dot = s.x_dot + tau * xacc;
    s.x = s.x + tau * s.x_dot;
    s.theta_dot = s.theta_dot + tau * thetaacc;
    s.theta = s.theta + tau * s.theta_dot;
  }
  return s;
}

bool gymnasium_terminated(const State64& s) {
  const double x_threshold = 2.4, theta_threshold = 12 * 2 * 3.14159265358979323846 / 360;
  return s.x < -x_threshold || s.x > x_threshold || s.theta < -theta_threshold || s.theta > theta_threshold;
}

// The larger of two differences. Written as a comparison: aarch64 g++ 12
// -O2 stops with an internal compiler error on std::fmax reductions here.
double larger(double a, double b) { return b > a ? b : a; }

double worst_difference(const PlantState& s, const State64& d) {
  const double e[4] = {std::fabs(s.x[0] - d.x), std::fabs(s.x[1] - d.x_dot), std::fabs(s.x[2] - d.theta),
                       std::fabs(s.x[3] - d.theta_dot)};
  return larger(larger(e[0], e[1]), larger(e[2], e[3]));
}

// The difference relative to the component's size once it exceeds 1: a
// pushed cart runs to |x| ~ 70 m in 200 steps, where one float ulp is 8e-6.
double worst_scaled_difference(const PlantState& s, const State64& d) {
  const double v[4] = {d.x, d.x_dot, d.theta, d.theta_dot};
  double worst = 0.0;
  for (int c = 0; c < 4; ++c) worst = larger(worst, std::fabs(s.x[c] - v[c]) / larger(1.0, std::fabs(v[c])));
  return worst;
}

PlantConfig cartpole(bool semi_implicit) {
  PlantConfig p;
  p.kind = PlantKind::kCartPole;
  p.cartpole.semi_implicit = semi_implicit;
  return p;
}

// The fixed action sequences: alternating, in blocks of three, all left,
// all right, and uniform draws.
std::uint32_t action_of(int sequence, std::uint32_t t, Rng& rng) {
  switch (sequence) {
    case 0: return t % 2u;
    case 1: return (t / 3u) % 2u;
    case 2: return 0u;
    case 3: return 1u;
    default: return rng_below(rng, 2);
  }
}

}  // namespace

TEST_CASE("cartpole's description: 4 observations, 2 actions, reward 1, 500 steps, Gymnasium's box") {
  const PlantSpec spec = plant_spec(cartpole(false));
  CHECK(std::string(spec.name) == "cartpole");
  CHECK(spec.observation_size == 4u);
  CHECK(spec.action_count == 2u);
  CHECK(spec.state_size == 4u);
  CHECK(spec.horizon == 500u);
  CHECK(spec.reward_min == 1.0f);
  CHECK(spec.reward_max == 1.0f);
  CHECK(spec.observation_high[0] == 4.8f);
  CHECK(spec.observation_high[2] == static_cast<float>(24.0 * 3.14159265358979323846 / 180.0));
  CHECK(std::isinf(spec.observation_high[1]));
  CHECK(std::isinf(spec.observation_low[3]));
  CHECK(CartPoleConfig{}.theta_threshold == static_cast<float>(12 * 2 * 3.14159265358979323846 / 360));
}

TEST_CASE("one step from any state matches Gymnasium's float64 step to float rounding, both integrators") {
  for (const bool semi : {false, true}) {
    CAPTURE(semi);
    const PlantConfig p = cartpole(semi);
    Rng rng = rng_from_seed(11);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      PlantState s;
      s.x[0] = rng_uniform(rng, -2.4f, 2.4f);
      s.x[1] = rng_uniform(rng, -3.0f, 3.0f);
      s.x[2] = rng_uniform(rng, -0.21f, 0.21f);
      s.x[3] = rng_uniform(rng, -3.0f, 3.0f);
      const State64 d{s.x[0], s.x[1], s.x[2], s.x[3]};
      const std::uint32_t action = rng_below(rng, 2);
      plant_step(p, &s, action);
      worst = larger(worst, worst_difference(s, gymnasium_step(d, static_cast<int>(action), semi)));
    }
    CHECK(worst < 2e-6);
  }
}

TEST_CASE("200 steps of fixed action sequences from several starts stay within 1e-4 of float64 (Euler)") {
  // Per component, relative to its size beyond 1 (worst_scaled_difference);
  // the absolute differences are printed.
  const PlantConfig p = cartpole(false);
  Rng starts = rng_from_seed(5);
  double worst_absolute = 0.0;
  for (int start = 0; start < 4; ++start) {
    const PlantState first = plant_reset(p, starts);
    for (int sequence = 0; sequence < 5; ++sequence) {
      CAPTURE(start);
      CAPTURE(sequence);
      PlantState s = first;
      State64 d{first.x[0], first.x[1], first.x[2], first.x[3]};
      Rng actions = rng_from_seed(100u + static_cast<std::uint64_t>(sequence));
      double worst = 0.0;
      bool ended = false;
      for (std::uint32_t t = 0; t < 200; ++t) {
        const std::uint32_t a = action_of(sequence, t, actions);
        const PlantStep out = plant_step(p, &s, a);
        d = gymnasium_step(d, static_cast<int>(a), false);
        worst = larger(worst, worst_scaled_difference(s, d));
        worst_absolute = larger(worst_absolute, worst_difference(s, d));
        // The rules on the first end, as Gymnasium's step and TimeLimit
        // give them: +1 every step, terminated after the update.
        CHECK(out.reward == 1.0f);
        if (!ended) {
          CHECK(out.terminated == gymnasium_terminated(d));
          ended = out.terminated;
        }
        CHECK_FALSE(out.truncated);  // 200 < the 500-step limit
        for (int c = 0; c < 4; ++c) CHECK(out.observation[c] == s.x[c]);
      }
      CHECK(ended);  // every one of these open-loop sequences drops the pole
      CHECK(worst < 1e-4);
    }
  }
  char line[96];
  std::snprintf(line, sizeof line, "largest absolute difference over 200 steps: %.3g", worst_absolute);
  MESSAGE(line);
}

TEST_CASE("the start state is U(-0.05, 0.05) on x, x_dot, theta, theta_dot in that order; 500 steps truncate") {
  const PlantConfig p = cartpole(false);
  Rng a = rng_from_seed(3), b = rng_from_seed(3);
  const PlantState s = plant_reset(p, a);
  for (int c = 0; c < 4; ++c) {
    CHECK(s.x[c] == rng_uniform(b, -0.05f, 0.05f));
    CHECK(std::fabs(s.x[c]) <= 0.05f);
  }
  // A balancing rule (push toward where the pole falls) keeps it within the
  // thresholds for the whole limit: the 500th step truncates, none before.
  PlantState rest = plant_reset(p, a);
  for (std::uint32_t t = 1; t <= 500; ++t) {
    const PlantStep out = plant_step(p, &rest, rest.x[2] + 0.5f * rest.x[3] > 0.0f ? 1u : 0u);
    REQUIRE_FALSE(out.terminated);
    CHECK(out.truncated == (t == 500u));
  }
}

TEST_CASE("a float trajectory's drift from float64 over 500 steps, as lib/README.md reports it") {
  // Measured, not bounded: near the upright equilibrium the dynamics double
  // an error every ~0.2 s, so a sequence that keeps the pole up for long
  // amplifies the first rounding difference; a pole that has fallen swings
  // and drifts little. Printed for the record; asserted only to be finite.
  // Sequence 5 is the actions a balancing rule takes on the float64
  // trajectory, replayed on the float one: the pole stays up, and the
  // difference grows with it.
  const PlantConfig p = cartpole(false);
  Rng starts = rng_from_seed(5);
  for (int sequence = 0; sequence < 6; ++sequence) {
    PlantState s = plant_reset(p, starts);
    State64 d{s.x[0], s.x[1], s.x[2], s.x[3]};
    Rng actions = rng_from_seed(100u + static_cast<std::uint64_t>(sequence));
    double worst = 0.0;
    for (std::uint32_t t = 0; t < 500; ++t) {
      const std::uint32_t a =
          sequence == 5 ? (d.theta + 0.5 * d.theta_dot > 0.0 ? 1u : 0u) : action_of(sequence, t, actions);
      plant_step(p, &s, a);
      d = gymnasium_step(d, static_cast<int>(a), false);
      worst = larger(worst, worst_difference(s, d));
    }
    CHECK(std::isfinite(worst));
    char line[96];
    std::snprintf(line, sizeof line, "sequence %d: max |float - float64| over 500 steps %.3g", sequence, worst);
    MESSAGE(line);
  }
}

TEST_CASE("every invalid CartPole parameter is refused with its name; states outside the box are refused") {
  struct Case {
    void (*edit)(CartPoleConfig&);
    const char* name;
  };
  const Case cases[] = {
      {[](CartPoleConfig& c) { c.gravity = 0.0f; }, "cartpole.gravity"},
      {[](CartPoleConfig& c) { c.cart_mass = -1.0f; }, "cartpole.cart_mass"},
      {[](CartPoleConfig& c) { c.pole_mass = std::nanf(""); }, "cartpole.pole_mass"},
      {[](CartPoleConfig& c) { c.half_length = 0.0f; }, "cartpole.half_length"},
      {[](CartPoleConfig& c) { c.force = -10.0f; }, "cartpole.force"},
      {[](CartPoleConfig& c) { c.tau = 0.0f; }, "cartpole.tau"},
      {[](CartPoleConfig& c) { c.x_threshold = 0.0f; }, "cartpole.x_threshold"},
      {[](CartPoleConfig& c) { c.theta_threshold = 2.0f; }, "cartpole.theta_threshold"},
      {[](CartPoleConfig& c) { c.init_range = -0.1f; }, "cartpole.init_range"},
      {[](CartPoleConfig& c) { c.init_range = 0.3f; }, "cartpole.init_range"},  // beyond 12 degrees
      {[](CartPoleConfig& c) { c.probe_speed = std::numeric_limits<float>::infinity(); }, "cartpole.probe_speed"},
      {[](CartPoleConfig& c) { c.horizon = 0; }, "cartpole.horizon"},
  };
  for (const Case& k : cases) {
    CAPTURE(k.name);
    PlantConfig p = cartpole(false);
    k.edit(p.cartpole);
    const Status s = plant_validate(p);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(k.name) != std::string::npos);
  }
  const PlantConfig p = cartpole(false);
  for (const int component : {0, 2}) {
    for (const float sign : {-1.0f, 1.0f}) {
      PlantState s;
      s.x[component] = sign * (component == 0 ? 4.9f : 0.42f);
      CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
    }
  }
}
