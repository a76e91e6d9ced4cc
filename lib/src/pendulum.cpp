#include "nasdqn/pendulum.h"

#include "checks.h"
#include "nasdqn/dmath.h"

namespace nasdqn {
namespace {
// float(pi) is 3.14159274..., a hair above pi; we wrap into (-kPi, kPi] with
// that same float so the interval is closed under the arithmetic we do.
constexpr float kPi = 3.14159265358979323846f;
constexpr float kTwoPi = 6.28318530717958647692f;
}  // namespace

float wrap_angle(float theta) {
  // One Euler step moves theta by at most max_speed*dt, so the loops run once
  // on the hot path; they only repeat for explicitly set far-away angles.
  // Bounded so a huge finite input cannot spin: beyond 2^24 rad the wrap has
  // no meaningful precision anyway.
  for (int i = 0; i < 64 && theta > kPi; ++i) theta = theta - kTwoPi;
  for (int i = 0; i < 64 && theta <= -kPi; ++i) theta = theta + kTwoPi;
  if (theta > kPi || theta <= -kPi) theta = 0.0f;
  return theta;
}

Status pendulum_validate(const PendulumConfig& c) {
  NASDQN_RETURN_IF_ERROR(check_positive(c.gravity, "pendulum.gravity must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.mass, "pendulum.mass must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.length, "pendulum.length must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.dt, "pendulum.dt must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.max_speed, "pendulum.max_speed must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.max_torque, "pendulum.max_torque must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.torque_cost, "pendulum.torque_cost must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.init_theta, "pendulum.init_theta must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.init_omega, "pendulum.init_omega must be finite and >= 0"));
  if (c.init_theta > kPi) {
    return make_error(StatusCode::kInvalidArgument, "pendulum.init_theta must be <= pi");
  }
  if (c.init_omega > c.max_speed) {
    return make_error(StatusCode::kInvalidArgument, "pendulum.init_omega must be <= pendulum.max_speed");
  }
  if (c.horizon == 0u) {
    return make_error(StatusCode::kInvalidArgument, "pendulum.horizon must be >= 1");
  }
  return ok_status();
}

PendulumState pendulum_reset(const PendulumConfig& c, Rng& env_rng) {
  PendulumState s;
  s.theta = rng_uniform(env_rng, -c.init_theta, c.init_theta);
  s.omega = rng_uniform(env_rng, -c.init_omega, c.init_omega);
  s.t = 0;
  return s;
}

Status pendulum_set_state(const PendulumConfig& c, float theta, float omega,
                          PendulumState* state) {
  if (!is_finite(theta) || !is_finite(omega)) {
    return make_error(StatusCode::kNonFinite, "pendulum state must be finite");
  }
  if (omega > c.max_speed || omega < -c.max_speed) {
    return make_error(StatusCode::kInvalidArgument, "pendulum omega must lie within +-max_speed");
  }
  state->theta = wrap_angle(theta);
  state->omega = omega;
  state->t = 0;
  return ok_status();
}

void pendulum_observe(const PendulumState& s, float obs[kObservationSize]) {
  obs[0] = dmath::cos(s.theta);
  obs[1] = dmath::sin(s.theta);
  obs[2] = s.omega;
}

PendulumStep pendulum_step_unchecked(const PendulumConfig& c, PendulumState* s,
                                     std::uint32_t action) {
  PendulumStep out;
  const float tau = static_cast<float>(static_cast<int>(action) - 1) * c.max_torque;
  out.reward = dmath::cos(s->theta) - c.torque_cost * (tau * tau);

  const float angular_accel =
      (c.gravity / c.length) * dmath::sin(s->theta) + tau / (c.mass * (c.length * c.length));
  float omega = s->omega + angular_accel * c.dt;
  if (omega > c.max_speed) omega = c.max_speed;
  if (omega < -c.max_speed) omega = -c.max_speed;
  s->omega = omega;
  s->theta = wrap_angle(s->theta + omega * c.dt);
  s->t += 1u;

  pendulum_observe(*s, out.observation);
  out.done = s->t >= c.horizon;
  return out;
}

Status pendulum_step(const PendulumConfig& c, PendulumState* s, std::uint32_t action,
                     PendulumStep* out) {
  if (action >= static_cast<std::uint32_t>(kActionCount)) {
    return make_error(StatusCode::kInvalidArgument, "pendulum action must be 0, 1 or 2");
  }
  if (!is_finite(s->theta) || !is_finite(s->omega)) {
    return make_error(StatusCode::kNonFinite, "pendulum state is not finite");
  }
  if (s->t >= c.horizon) {
    return make_error(StatusCode::kFailedPrecondition, "pendulum episode is over; reset first");
  }
  *out = pendulum_step_unchecked(c, s, action);
  return ok_status();
}

}  // namespace nasdqn
