// Acrobot-v1 against its own float64 reference: Gymnasium's _dsdt, rk4,
// wrap and bound (gymnasium/envs/classic_control/acrobot.py) written out
// here in double with the C library's cos and sin, stepped beside the
// library's float plant.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>

#include "nasdqn/plant.h"

using namespace nasdqn;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct State64 {
  double s[4];
};

// Gymnasium's _dsdt ("book"), in its order of operations.
void dsdt(const double* s, double a, double* out) {
  const double m1 = 1.0, m2 = 1.0, l1 = 1.0, lc1 = 0.5, lc2 = 0.5, I1 = 1.0, I2 = 1.0, g = 9.8;
  const double theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  const double d1 = m1 * (lc1 * lc1) + m2 * ((l1 * l1) + (lc2 * lc2) + 2 * l1 * lc2 * std::cos(theta2)) + I1 + I2;
  const double d2 = m2 * ((lc2 * lc2) + l1 * lc2 * std::cos(theta2)) + I2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * (dtheta2 * dtheta2) * std::sin(theta2) -
                      2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - kPi / 2) + phi2;
  const double ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * (dtheta1 * dtheta1) * std::sin(theta2) - phi2) /
                          (m2 * (lc2 * lc2) + I2 - (d2 * d2) / d1);
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  out[0] = dtheta1;
  out[1] = dtheta2;
  out[2] = ddtheta1;
  out[3] = ddtheta2;
}

double wrap(double x) {
  const double diff = kPi - (-kPi);
  while (x > kPi) x = x - diff;
  while (x < -kPi) x = x + diff;
  return x;
}

double bound(double x, double m) { return std::fmin(std::fmax(x, -m), m); }

// One step: rk4 over [0, 0.2], the angles wrapped, the rates bounded.
State64 gymnasium_step(State64 y0, int action, bool* terminated) {
  const double torque = action == 0 ? -1.0 : (action == 1 ? 0.0 : 1.0);
  const double dt = 0.2, dt2 = dt / 2.0;
  double k1[4], k2[4], k3[4], k4[4], y[4];
  dsdt(y0.s, torque, k1);
  for (int d = 0; d < 4; ++d) y[d] = y0.s[d] + dt2 * k1[d];
  dsdt(y, torque, k2);
  for (int d = 0; d < 4; ++d) y[d] = y0.s[d] + dt2 * k2[d];
  dsdt(y, torque, k3);
  for (int d = 0; d < 4; ++d) y[d] = y0.s[d] + dt * k3[d];
  dsdt(y, torque, k4);
  State64 n;
  for (int d = 0; d < 4; ++d) n.s[d] = y0.s[d] + dt / 6.0 * (k1[d] + 2 * k2[d] + 2 * k3[d] + k4[d]);
  n.s[0] = wrap(n.s[0]);
  n.s[1] = wrap(n.s[1]);
  n.s[2] = bound(n.s[2], 4 * kPi);
  n.s[3] = bound(n.s[3], 9 * kPi);
  *terminated = -std::cos(n.s[0]) - std::cos(n.s[1] + n.s[0]) > 1.0;
  return n;
}

double larger(double a, double b) { return b > a ? b : a; }

// The difference per component, the angles' on the circle (a wrap may put
// one side at -pi and the other at pi).
double difference(const PlantState& s, const State64& d) {
  double worst = 0.0;
  for (int c = 0; c < 4; ++c) {
    double e = std::fabs(s.x[c] - d.s[c]);
    if (c < 2) e = std::fmin(e, 2 * kPi - e);
    worst = larger(worst, e);
  }
  return worst;
}

PlantConfig acrobot() {
  PlantConfig p;
  p.kind = PlantKind::kAcrobot;
  return p;
}

}  // namespace

TEST_CASE("acrobot's description: 6 observations, 3 actions, reward -1 or 0, 500 steps, Gymnasium's box") {
  const PlantSpec spec = plant_spec(acrobot());
  CHECK(std::string(spec.name) == "acrobot");
  CHECK(spec.observation_size == 6u);
  CHECK(spec.action_count == 3u);
  CHECK(spec.state_size == 4u);
  CHECK(spec.horizon == 500u);
  CHECK(spec.reward_min == -1.0f);
  CHECK(spec.reward_max == 0.0f);
  CHECK(spec.safe_action == 1u);
  CHECK(spec.observation_high[0] == 1.0f);
  CHECK(spec.observation_high[4] == static_cast<float>(4 * kPi));
  CHECK(spec.observation_high[5] == static_cast<float>(9 * kPi));
  CHECK(spec.solved_return == -100.0f);
  CHECK(std::string(spec.gymnasium_id) == "Acrobot-v1");
  PlantKind kind = PlantKind::kPendulum;
  REQUIRE(plant_from_name("acrobot", &kind));
  CHECK(kind == PlantKind::kAcrobot);
}

// How far one float step moves when one component of its input moves by
// one float ulp: the step's own condition at that state. At rates near the
// limits (4 pi, 9 pi) a one-ulp nudge moves the result by up to 2e-3.
double one_ulp_sensitivity(const PlantConfig& p, const PlantState& start, std::uint32_t action) {
  PlantState base = start;
  plant_step(p, &base, action);
  double worst = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (const float direction : {-100.0f, 100.0f}) {
      PlantState nudged = start;
      nudged.x[c] = std::nextafter(nudged.x[c], direction);
      plant_step(p, &nudged, action);
      State64 as64{{nudged.x[0], nudged.x[1], nudged.x[2], nudged.x[3]}};
      worst = larger(worst, difference(base, as64));
    }
  }
  return worst;
}

TEST_CASE("one acrobot step from any state matches Gymnasium's float64 step as closely as float allows") {
  const PlantConfig p = acrobot();
  Rng rng = rng_from_seed(31);
  double worst = 0.0, worst_ratio = 0.0, worst_ulps = 0.0;
  int disagreements = 0;
  for (int k = 0; k < 20000; ++k) {
    PlantState s;
    s.x[0] = rng_uniform(rng, -3.1f, 3.1f);
    s.x[1] = rng_uniform(rng, -3.1f, 3.1f);
    s.x[2] = rng_uniform(rng, -12.0f, 12.0f);
    s.x[3] = rng_uniform(rng, -28.0f, 28.0f);
    const PlantState start = s;
    State64 d{{s.x[0], s.x[1], s.x[2], s.x[3]}};
    const std::uint32_t action = rng_below(rng, 3);
    const PlantStep out = plant_step(p, &s, action);
    bool terminated = false;
    const State64 e = gymnasium_step(d, static_cast<int>(action), &terminated);
    const double diff = difference(s, e);
    worst = larger(worst, diff);
    // Within what eight ulps of the input would move the float step (plus
    // 2e-6 at the best-conditioned states): RK4 rounds its four stage
    // inputs and their weighted sum, each error as large as one ulp of
    // input. The measured worst is printed in ulps.
    const double ulp = one_ulp_sensitivity(p, start, action);
    const double allowed = 8.0 * ulp + 2e-6;
    if (ulp > 1e-6) worst_ulps = larger(worst_ulps, diff / ulp);  // where an ulp moves it measurably
    worst_ratio = larger(worst_ratio, diff / allowed);
    CHECK(diff <= allowed);
    disagreements += out.terminated != terminated ? 1 : 0;  // only at the edge of the rule
    CHECK(out.reward == (out.terminated ? 0.0f : -1.0f));
  }
  char line[160];
  std::snprintf(line, sizeof line,
                "one step: largest difference %.3g, at most %.2f of the allowance (%.1f input ulps where one moves it by more than 1e-6); rule "
                "disagreements %d of 20000",
                worst, worst_ratio, worst_ulps, disagreements);
  MESSAGE(line);
  CHECK(disagreements <= 2);
}

TEST_CASE("acrobot trajectories of fixed action sequences beside float64: the rules agree, the drift is printed") {
  const PlantConfig p = acrobot();
  Rng starts = rng_from_seed(7);
  double worst_50 = 0.0, worst_200 = 0.0;
  for (int start = 0; start < 4; ++start) {
    const PlantState first = plant_reset(p, starts);
    for (int sequence = 0; sequence < 4; ++sequence) {
      CAPTURE(start);
      CAPTURE(sequence);
      PlantState s = first;
      State64 d{{first.x[0], first.x[1], first.x[2], first.x[3]}};
      Rng actions = rng_from_seed(500u + static_cast<std::uint64_t>(sequence));
      for (std::uint32_t t = 0; t < 200; ++t) {
        // Constant torque each way, alternating every 5 steps, uniform draws.
        const std::uint32_t a = sequence == 0   ? 0u
                                : sequence == 1 ? 2u
                                : sequence == 2 ? ((t / 5u) % 2u == 0u ? 0u : 2u)
                                                : rng_below(actions, 3);
        const PlantStep out = plant_step(p, &s, a);
        bool terminated = false;
        d = gymnasium_step(d, static_cast<int>(a), &terminated);
        const double e = difference(s, d);
        if (t < 50u) worst_50 = larger(worst_50, e);
        worst_200 = larger(worst_200, e);
        if (e < 1e-4) CHECK(out.terminated == terminated);  // while the two still agree
        if (out.terminated) break;
      }
    }
  }
  char line[128];
  std::snprintf(line, sizeof line, "largest difference: %.3g over the first 50 steps, %.3g over 200", worst_50,
                worst_200);
  MESSAGE(line);
  CHECK(worst_50 < 1e-2);
}

TEST_CASE("acrobot starts at U(-0.1, 0.1) on all four and wraps its angles into [-pi, pi]") {
  const PlantConfig p = acrobot();
  Rng rng = rng_from_seed(13);
  for (int k = 0; k < 1000; ++k) {
    const PlantState s = plant_reset(p, rng);
    for (int c = 0; c < 4; ++c) {
      CHECK(s.x[c] >= -0.1f);
      CHECK(s.x[c] <= 0.1f);
    }
  }
  PlantState s;
  s.x[0] = 3.1f;
  s.x[2] = 12.0f;  // carries theta1 past pi
  plant_step(p, &s, 1);
  CHECK(s.x[0] >= -3.1416f);
  CHECK(s.x[0] <= 3.1416f);
  CHECK(plant_check_state(p, s).ok());
}

TEST_CASE("every invalid Acrobot parameter is refused with its name; states outside the box are refused") {
  struct Case {
    void (*edit)(AcrobotConfig&);
    const char* name;
  };
  const Case cases[] = {
      {[](AcrobotConfig& c) { c.dt = 0.0f; }, "acrobot.dt"},
      {[](AcrobotConfig& c) { c.link_length_1 = -1.0f; }, "acrobot.link_length_1"},
      {[](AcrobotConfig& c) { c.link_mass_1 = 0.0f; }, "acrobot.link_mass_1"},
      {[](AcrobotConfig& c) { c.link_mass_2 = std::nanf(""); }, "acrobot.link_mass_2"},
      {[](AcrobotConfig& c) { c.link_com_1 = -0.5f; }, "acrobot.link_com_1"},
      {[](AcrobotConfig& c) { c.link_com_2 = std::numeric_limits<float>::infinity(); }, "acrobot.link_com_2"},
      {[](AcrobotConfig& c) { c.link_moi = 0.0f; }, "acrobot.link_moi"},
      {[](AcrobotConfig& c) { c.max_vel_1 = 0.0f; }, "acrobot.max_vel_1"},
      {[](AcrobotConfig& c) { c.max_vel_2 = -1.0f; }, "acrobot.max_vel_2"},
      {[](AcrobotConfig& c) { c.torque = -1.0f; }, "acrobot.torque"},
      {[](AcrobotConfig& c) { c.gravity = -9.8f; }, "acrobot.gravity"},
      {[](AcrobotConfig& c) { c.init_range = 2.0f; }, "acrobot.init_range"},
      {[](AcrobotConfig& c) { c.horizon = 0; }, "acrobot.horizon"},
  };
  for (const Case& k : cases) {
    CAPTURE(k.name);
    PlantConfig p = acrobot();
    k.edit(p.acrobot);
    const Status s = plant_validate(p);
    CHECK_FALSE(s.ok());
    CHECK(std::string(s.message).find(k.name) != std::string::npos);
  }
  const PlantConfig p = acrobot();
  PlantState s;
  s.x[1] = 3.2f;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
  s.x[1] = 0.0f;
  s.x[3] = 30.0f;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
  s.x[3] = std::nanf("");
  CHECK(plant_check_state(p, s).code == StatusCode::kNonFinite);
  s.x[3] = 0.0f;
  s.t = 501;
  CHECK(plant_check_state(p, s).code == StatusCode::kInvalidArgument);
}
