// Acrobot-v1 as a table entry (nasdqn/acrobot.h): its state is the two
// angles and their rates, its observation their cosines, sines and rates;
// every step rewards -1 until the free end swings above the bar.
#include "checks.h"
#include "nasdqn/acrobot.h"
#include "nasdqn/dmath.h"
#include "plant_table.h"

namespace nasdqn {
namespace {

constexpr std::uint32_t kStateSize = 4;
constexpr std::uint32_t kObservationSize = 6;
constexpr float kPi = 3.14159265f;

Status acrobot_plant_validate(const PlantConfig& p) {
  const AcrobotConfig& c = p.acrobot;
  NASDQN_RETURN_IF_ERROR(check_positive(c.dt, "acrobot.dt must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.link_length_1, "acrobot.link_length_1 must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.link_mass_1, "acrobot.link_mass_1 must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.link_mass_2, "acrobot.link_mass_2 must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.link_com_1, "acrobot.link_com_1 must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.link_com_2, "acrobot.link_com_2 must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.link_moi, "acrobot.link_moi must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.max_vel_1, "acrobot.max_vel_1 must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.max_vel_2, "acrobot.max_vel_2 must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.torque, "acrobot.torque must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.gravity, "acrobot.gravity must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.init_range, 0.0f, 1.0f, "acrobot.init_range must be finite and in [0, 1]"));
  if (c.horizon == 0u) return make_error(StatusCode::kInvalidArgument, "acrobot.horizon must be >= 1");
  return ok_status();
}

PlantSpec acrobot_plant_spec(const PlantConfig& p) {
  const AcrobotConfig& c = p.acrobot;
  PlantSpec s;
  s.name = "acrobot";
  s.observation_names = "cos_theta1,sin_theta1,cos_theta2,sin_theta2,dtheta1,dtheta2";
  s.observation_size = kObservationSize;
  s.action_count = 3;
  s.state_size = kStateSize;
  // Gymnasium's observation space.
  const float bound[kObservationSize] = {1.0f, 1.0f, 1.0f, 1.0f, c.max_vel_1, c.max_vel_2};
  for (std::uint32_t d = 0; d < kObservationSize; ++d) {
    s.observation_low[d] = -bound[d];
    s.observation_high[d] = bound[d];
  }
  s.safe_action = 1;  // no torque
  s.reward_min = -1.0f;
  s.reward_max = 0.0f;
  s.horizon = c.horizon;
  s.gymnasium_id = "Acrobot-v1";
  s.solved_return = -100.0f;  // gymnasium/envs/__init__.py
  return s;
}

PlantState acrobot_plant_reset(const PlantConfig& p, Rng& rng) {
  const float r = p.acrobot.init_range;
  PlantState s;
  for (std::uint32_t d = 0; d < kStateSize; ++d) s.x[d] = rng_uniform(rng, -r, r);
  s.t = 0;
  return s;
}

void acrobot_plant_observe(const PlantConfig&, const PlantState& s, float* observation) {
  observation[0] = dmath::cos(s.x[0]);
  observation[1] = dmath::sin(s.x[0]);
  observation[2] = dmath::cos(s.x[1]);
  observation[3] = dmath::sin(s.x[1]);
  observation[4] = s.x[2];
  observation[5] = s.x[3];
}

// ds/dt of Gymnasium's _dsdt, in its order of operations (Python's `x**2`
// as x * x, evaluated before the products around it).
void derivative(const AcrobotConfig& c, const float* s, float torque, float* ds) {
  const float m1 = c.link_mass_1, m2 = c.link_mass_2, l1 = c.link_length_1, lc1 = c.link_com_1,
              lc2 = c.link_com_2, i1 = c.link_moi, i2 = c.link_moi, g = c.gravity;
  const float theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  const float cos2 = dmath::cos(theta2);
  const float sin2 = dmath::sin(theta2);
  const float d1 = m1 * (lc1 * lc1) + m2 * ((l1 * l1) + (lc2 * lc2) + 2.0f * l1 * lc2 * cos2) + i1 + i2;
  const float d2 = m2 * ((lc2 * lc2) + l1 * lc2 * cos2) + i2;
  const float phi2 = m2 * lc2 * g * dmath::cos(theta1 + theta2 - kPi / 2.0f);
  const float phi1 = -m2 * l1 * lc2 * (dtheta2 * dtheta2) * sin2 - 2.0f * m2 * l1 * lc2 * dtheta2 * dtheta1 * sin2 +
                     (m1 * lc1 + m2 * l1) * g * dmath::cos(theta1 - kPi / 2.0f) + phi2;
  float ddtheta2;
  if (c.nips) {
    ddtheta2 = (torque + d2 / d1 * phi1 - phi2) / (m2 * (lc2 * lc2) + i2 - (d2 * d2) / d1);
  } else {
    ddtheta2 = (torque + d2 / d1 * phi1 - m2 * l1 * lc2 * (dtheta1 * dtheta1) * sin2 - phi2) /
               (m2 * (lc2 * lc2) + i2 - (d2 * d2) / d1);
  }
  const float ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  ds[0] = dtheta1;
  ds[1] = dtheta2;
  ds[2] = ddtheta1;
  ds[3] = ddtheta2;
}

// Gymnasium's wrap(x, -pi, pi) and bound(x, -m, m).
float wrap(float x) {
  const float diff = kPi - (-kPi);
  while (x > kPi) x = x - diff;
  while (x < -kPi) x = x + diff;
  return x;
}

float bound(float x, float m) {
  const float low = x > -m ? x : -m;
  return low < m ? low : m;
}

PlantStep acrobot_plant_step(const PlantConfig& p, PlantState* s, std::uint32_t action) {
  const AcrobotConfig& c = p.acrobot;
  const float torque = static_cast<float>(static_cast<int>(action) - 1) * c.torque;
  // One RK4 step over [0, dt], as Gymnasium's rk4: y0 + dt/6 (k1 + 2 k2 + 2 k3 + k4).
  const float dt = c.dt, dt2 = c.dt / 2.0f;
  float k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize], y[kStateSize];
  derivative(c, s->x, torque, k1);
  for (std::uint32_t d = 0; d < kStateSize; ++d) y[d] = s->x[d] + dt2 * k1[d];
  derivative(c, y, torque, k2);
  for (std::uint32_t d = 0; d < kStateSize; ++d) y[d] = s->x[d] + dt2 * k2[d];
  derivative(c, y, torque, k3);
  for (std::uint32_t d = 0; d < kStateSize; ++d) y[d] = s->x[d] + dt * k3[d];
  derivative(c, y, torque, k4);
  const float sixth = dt / 6.0f;
  for (std::uint32_t d = 0; d < kStateSize; ++d) {
    s->x[d] = s->x[d] + sixth * (k1[d] + 2.0f * k2[d] + 2.0f * k3[d] + k4[d]);
  }
  s->x[0] = wrap(s->x[0]);
  s->x[1] = wrap(s->x[1]);
  s->x[2] = bound(s->x[2], c.max_vel_1);
  s->x[3] = bound(s->x[3], c.max_vel_2);
  s->t += 1u;
  PlantStep out;
  acrobot_plant_observe(p, *s, out.observation);
  out.terminated = -dmath::cos(s->x[0]) - dmath::cos(s->x[1] + s->x[0]) > 1.0f;
  out.reward = out.terminated ? 0.0f : -1.0f;
  out.truncated = !out.terminated && s->t >= c.horizon;
  return out;
}

Status acrobot_plant_check_state(const PlantConfig& p, const PlantState& s) {
  const AcrobotConfig& c = p.acrobot;
  for (std::uint32_t d = 0; d < kStateSize; ++d) {
    if (!is_finite(s.x[d])) return make_error(StatusCode::kNonFinite, "acrobot state must be finite");
  }
  if (s.x[0] < -kPi || s.x[0] > kPi || s.x[1] < -kPi || s.x[1] > kPi || s.x[2] < -c.max_vel_1 ||
      s.x[2] > c.max_vel_1 || s.x[3] < -c.max_vel_2 || s.x[3] > c.max_vel_2) {
    return make_error(StatusCode::kInvalidArgument,
                      "acrobot state must have angles in [-pi, pi] and rates within max_vel_1 and max_vel_2");
  }
  if (s.t > c.horizon) return make_error(StatusCode::kInvalidArgument, "acrobot state is past its horizon");
  return ok_status();
}

// Both angles anywhere on the circle, the rates anywhere within their
// limits, as observations; the pendulum's probe box does not apply.
void acrobot_plant_synthetic(const PlantConfig& p, const ProbeBox&, Rng& rng, float* observation) {
  const AcrobotConfig& c = p.acrobot;
  PlantState s;
  s.x[0] = rng_uniform(rng, -kPi, kPi);
  s.x[1] = rng_uniform(rng, -kPi, kPi);
  s.x[2] = rng_uniform(rng, -c.max_vel_1, c.max_vel_1);
  s.x[3] = rng_uniform(rng, -c.max_vel_2, c.max_vel_2);
  acrobot_plant_observe(p, s, observation);
}

}  // namespace

const PlantOps kAcrobotPlant = {"acrobot",
                                acrobot_plant_validate,
                                acrobot_plant_spec,
                                acrobot_plant_reset,
                                acrobot_plant_observe,
                                acrobot_plant_step,
                                acrobot_plant_check_state,
                                acrobot_plant_synthetic};

}  // namespace nasdqn
