// The pendulum against the paper's equations (section 2.1), worked by hand
// in double precision, plus the edge rules: wrap, saturation, errors.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "nasdqn/dmath.h"
#include "nasdqn/pendulum.h"

using namespace nasdqn;

namespace {
struct Hand {
  double theta, omega, reward;
};
// One semi-implicit Euler step of the paper, in double.
Hand hand_step(double theta, double omega, int action) {
  const double g = 9.8, m = 1.0, l = 1.0, dt = 0.02, wmax = 8.0;
  const double tau = (action - 1) * 2.0;
  const double reward = std::cos(theta) - 0.001 * tau * tau;
  double w = omega + (g / l * std::sin(theta) + tau / (m * l * l)) * dt;
  w = w > wmax ? wmax : (w < -wmax ? -wmax : w);
  double th = theta + w * dt;
  const double pi = 3.14159265358979323846;
  if (th > pi) th -= 2 * pi;
  if (th <= -pi) th += 2 * pi;
  return {th, w, reward};
}
}  // namespace

TEST_CASE("a step matches the hand-derived update for each action") {
  const PendulumConfig c;
  for (int a = 0; a < 3; ++a) {
    PendulumState s;
    REQUIRE(pendulum_set_state(c, 0.1f, -0.05f, &s).ok());
    PendulumStep out;
    REQUIRE(pendulum_step(c, &s, static_cast<std::uint32_t>(a), &out).ok());
    const Hand h = hand_step(0.1f, -0.05f, a);
    CHECK(s.theta == doctest::Approx(h.theta).epsilon(1e-6));
    CHECK(s.omega == doctest::Approx(h.omega).epsilon(1e-5));
    CHECK(out.reward == doctest::Approx(h.reward).epsilon(1e-6));
    CHECK(out.observation[0] == doctest::Approx(std::cos(h.theta)).epsilon(1e-6));
    CHECK(out.observation[1] == doctest::Approx(std::sin(h.theta)).epsilon(1e-5));
    CHECK(out.observation[2] == s.omega);
    CHECK(s.t == 1u);
  }
}

TEST_CASE("worked example: theta=0.1, omega=0, full positive torque") {
  // omega' = (9.8 sin 0.1 + 2) * 0.02 = (0.978367... + 2) * 0.02 = 0.0595673
  // theta' = 0.1 + 0.0595673 * 0.02 = 0.1011913
  // reward = cos(0.1) - 0.001 * 4 = 0.995004 - 0.004 = 0.991004
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 0.1f, 0.0f, &s).ok());
  PendulumStep out;
  REQUIRE(pendulum_step(c, &s, 2, &out).ok());
  CHECK(s.omega == doctest::Approx(0.0595673).epsilon(1e-5));
  CHECK(s.theta == doctest::Approx(0.1011913).epsilon(1e-6));
  CHECK(out.reward == doctest::Approx(0.991004).epsilon(1e-6));
}

TEST_CASE("the step is the equations in float, bit for bit") {
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, -0.3f, 1.25f, &s).ok());
  const float theta = s.theta, omega = s.omega;
  const PendulumStep out = pendulum_step_unchecked(c, &s, 0);
  const float tau = -2.0f;
  const float w = omega + ((9.8f / 1.0f) * dmath::sin(theta) + tau / (1.0f * (1.0f * 1.0f))) * 0.02f;
  CHECK(s.omega == w);
  CHECK(s.theta == theta + w * 0.02f);
  CHECK(out.reward == dmath::cos(theta) - 0.001f * (tau * tau));
}

TEST_CASE("reward is taken on the state before the step") {
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 1.0f, 5.0f, &s).ok());
  const PendulumStep out = pendulum_step_unchecked(c, &s, 1);
  CHECK(out.reward == doctest::Approx(std::cos(1.0)).epsilon(1e-6));
  CHECK(s.theta != doctest::Approx(1.0));
}

TEST_CASE("theta wraps into (-pi, pi]") {
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 3.13f, 8.0f, &s).ok());
  PendulumStep out = pendulum_step_unchecked(c, &s, 1);
  CHECK(s.theta < 0.0f);
  CHECK(s.theta > -3.1416f);
  CHECK(s.theta == doctest::Approx(3.13 + 8.0 * 0.02 - 2 * 3.14159265358979).epsilon(1e-5));
  REQUIRE(pendulum_set_state(c, -3.13f, -8.0f, &s).ok());
  out = pendulum_step_unchecked(c, &s, 1);
  CHECK(s.theta > 0.0f);
  // pi itself stays, -pi maps to +pi; far angles are brought back too.
  CHECK(wrap_angle(3.14159274f) == 3.14159274f);
  CHECK(wrap_angle(-3.14159274f) == doctest::Approx(3.14159274f));
  CHECK(wrap_angle(10.0f) == doctest::Approx(10.0 - 4 * 3.14159265358979).epsilon(1e-5));
  (void)out;
}

TEST_CASE("omega saturates at +-max_speed") {
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 1.5f, 7.99f, &s).ok());
  (void)pendulum_step_unchecked(c, &s, 2);
  CHECK(s.omega == 8.0f);
  REQUIRE(pendulum_set_state(c, -1.5f, -7.99f, &s).ok());
  (void)pendulum_step_unchecked(c, &s, 0);
  CHECK(s.omega == -8.0f);
}

TEST_CASE("episode ends at the horizon; stepping past it is an error") {
  PendulumConfig c;
  c.horizon = 3;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 0.0f, 0.0f, &s).ok());
  PendulumStep out;
  for (int k = 0; k < 3; ++k) {
    REQUIRE(pendulum_step(c, &s, 1, &out).ok());
    CHECK(out.done == (k == 2));
  }
  const PendulumState before = s;
  CHECK(pendulum_step(c, &s, 1, &out).code == StatusCode::kFailedPrecondition);
  CHECK(s.t == before.t);
}

TEST_CASE("bad actions and non-finite states are errors, state untouched") {
  const PendulumConfig c;
  PendulumState s;
  REQUIRE(pendulum_set_state(c, 0.2f, 0.1f, &s).ok());
  PendulumStep out;
  const Status bad = pendulum_step(c, &s, 3, &out);
  CHECK(bad.code == StatusCode::kInvalidArgument);
  CHECK(s.theta == 0.2f);
  CHECK(s.t == 0u);
  CHECK(pendulum_set_state(c, NAN, 0.0f, &s).code == StatusCode::kNonFinite);
  CHECK(pendulum_set_state(c, 0.0f, INFINITY, &s).code == StatusCode::kNonFinite);
  CHECK(pendulum_set_state(c, 0.0f, 9.0f, &s).code == StatusCode::kInvalidArgument);
  s.theta = NAN;
  CHECK(pendulum_step(c, &s, 1, &out).code == StatusCode::kNonFinite);
}

TEST_CASE("config validation names the bad field") {
  PendulumConfig c;
  CHECK(pendulum_validate(c).ok());
  c.dt = 0.0f;
  CHECK(pendulum_validate(c).code == StatusCode::kInvalidArgument);
  c = PendulumConfig{};
  c.gravity = NAN;
  CHECK(pendulum_validate(c).code == StatusCode::kNonFinite);
  c = PendulumConfig{};
  c.horizon = 0;
  CHECK(pendulum_validate(c).code == StatusCode::kInvalidArgument);
  c = PendulumConfig{};
  c.init_omega = 9.0f;
  CHECK(!pendulum_validate(c).ok());
}

TEST_CASE("reset draws theta0, omega0 from U(-0.1, 0.1)") {
  const PendulumConfig c;
  Rng rng = rng_for_stream(1, RngStream::kEnvironment);
  float lo = 1, hi = -1;
  for (int k = 0; k < 2000; ++k) {
    const PendulumState s = pendulum_reset(c, rng);
    REQUIRE(std::fabs(s.theta) <= 0.1f);
    REQUIRE(std::fabs(s.omega) <= 0.1f);
    lo = s.theta < lo ? s.theta : lo;
    hi = s.theta > hi ? s.theta : hi;
    CHECK(s.t == 0u);
  }
  CHECK(lo < -0.099f);
  CHECK(hi > 0.099f);
}

namespace {
// Mean return over `episodes` from the default initial states.
template <typename Policy>
double mean_return(Policy policy, int episodes) {
  const PendulumConfig c;
  Rng env = rng_for_stream(77, RngStream::kEnvironment);
  Rng act = rng_for_stream(77, RngStream::kExploration);
  double total = 0;
  for (int e = 0; e < episodes; ++e) {
    PendulumState s = pendulum_reset(c, env);
    for (std::uint32_t t = 0; t < c.horizon; ++t) total += pendulum_step_unchecked(c, &s, policy(s, act)).reward;
  }
  return total / episodes;
}
}  // namespace

TEST_CASE("calibration: zero torque ~134, random ~88, a balancing controller ~199.9") {
  const double zero = mean_return([](const PendulumState&, Rng&) { return 1u; }, 200);
  const double random = mean_return([](const PendulumState&, Rng& r) { return rng_below(r, 3); }, 200);
  // Bang-bang on a PD law: the best the three torques can do from near upright.
  const double pd = mean_return(
      [](const PendulumState& s, Rng&) {
        const float u = -(12.0f * s.theta + 3.0f * s.omega);
        return u > 0.6f ? 2u : (u < -0.6f ? 0u : 1u);
      },
      200);
  MESSAGE("zero torque " << zero << ", random " << random << ", PD " << pd);
  CHECK(zero == doctest::Approx(134).epsilon(0.05));
  CHECK(random == doctest::Approx(88).epsilon(0.08));
  CHECK(pd > 199.0);
}
