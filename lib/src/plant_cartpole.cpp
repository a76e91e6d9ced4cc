// CartPole-v1 as a table entry (nasdqn/cartpole.h): its state is the
// observation (x, x_dot, theta, theta_dot), every step rewards 1, a fall
// terminates and the horizon truncates.
#include <limits>

#include "checks.h"
#include "nasdqn/cartpole.h"
#include "nasdqn/dmath.h"
#include "plant_table.h"

namespace nasdqn {
namespace {

constexpr std::uint32_t kSize = 4;

Status cartpole_plant_validate(const PlantConfig& p) {
  const CartPoleConfig& c = p.cartpole;
  NASDQN_RETURN_IF_ERROR(check_positive(c.gravity, "cartpole.gravity must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.cart_mass, "cartpole.cart_mass must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.pole_mass, "cartpole.pole_mass must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.half_length, "cartpole.half_length must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.force, "cartpole.force must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.tau, "cartpole.tau must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.x_threshold, "cartpole.x_threshold must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.theta_threshold, 1e-6f, 1.5f,
                                        "cartpole.theta_threshold must be finite and in (0, 1.5] rad"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.init_range, "cartpole.init_range must be finite and >= 0"));
  if (c.init_range >= c.x_threshold || c.init_range >= c.theta_threshold) {
    return make_error(StatusCode::kInvalidArgument,
                      "cartpole.init_range must be below both thresholds (a start state must not have fallen)");
  }
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.probe_speed, "cartpole.probe_speed must be finite and >= 0"));
  if (c.horizon == 0u) return make_error(StatusCode::kInvalidArgument, "cartpole.horizon must be >= 1");
  return ok_status();
}

PlantSpec cartpole_plant_spec(const PlantConfig& p) {
  const CartPoleConfig& c = p.cartpole;
  PlantSpec s;
  s.name = "cartpole";
  s.observation_names = "x,x_dot,theta,theta_dot";
  s.observation_size = kSize;
  s.action_count = 2;
  s.state_size = kSize;
  // Gymnasium's observation space: twice the thresholds, the velocities
  // unbounded (left to the finiteness check).
  const float inf = std::numeric_limits<float>::infinity();
  const float bound[kSize] = {2.0f * c.x_threshold, inf, 2.0f * c.theta_threshold, inf};
  for (std::uint32_t d = 0; d < kSize; ++d) {
    s.observation_low[d] = -bound[d];
    s.observation_high[d] = bound[d];
  }
  // Both actions push; none adds no energy. 0 by convention.
  s.safe_action = 0;
  s.reward_min = 1.0f;
  s.reward_max = 1.0f;
  s.horizon = c.horizon;
  s.gymnasium_id = "CartPole-v1";
  s.solved_return = 475.0f;  // gymnasium/envs/__init__.py
  return s;
}

PlantState cartpole_plant_reset(const PlantConfig& p, Rng& rng) {
  const float r = p.cartpole.init_range;
  PlantState s;
  for (std::uint32_t d = 0; d < kSize; ++d) s.x[d] = rng_uniform(rng, -r, r);
  s.t = 0;
  return s;
}

void cartpole_plant_observe(const PlantConfig&, const PlantState& s, float* observation) {
  for (std::uint32_t d = 0; d < kSize; ++d) observation[d] = s.x[d];
}

bool fallen(const CartPoleConfig& c, const PlantState& s) {
  return s.x[0] < -c.x_threshold || s.x[0] > c.x_threshold || s.x[2] < -c.theta_threshold ||
         s.x[2] > c.theta_threshold;
}

PlantStep cartpole_plant_step(const PlantConfig& p, PlantState* s, std::uint32_t action) {
  const CartPoleConfig& c = p.cartpole;
  float x = s->x[0], x_dot = s->x[1], theta = s->x[2], theta_dot = s->x[3];
  const float force = action == 1u ? c.force : -c.force;
  const float cos_theta = dmath::cos(theta);
  const float sin_theta = dmath::sin(theta);
  // Gymnasium's expressions in its order of operations.
  const float total_mass = c.pole_mass + c.cart_mass;
  const float polemass_length = c.pole_mass * c.half_length;
  const float temp = (force + polemass_length * (theta_dot * theta_dot) * sin_theta) / total_mass;
  const float theta_acc = (c.gravity * sin_theta - cos_theta * temp) /
                          (c.half_length * (4.0f / 3.0f - c.pole_mass * (cos_theta * cos_theta) / total_mass));
  const float x_acc = temp - polemass_length * theta_acc * cos_theta / total_mass;
  if (!c.semi_implicit) {
    x = x + c.tau * x_dot;
    x_dot = x_dot + c.tau * x_acc;
    theta = theta + c.tau * theta_dot;
    theta_dot = theta_dot + c.tau * theta_acc;
  } else {
    x_dot = x_dot + c.tau * x_acc;
    x = x + c.tau * x_dot;
    theta_dot = theta_dot + c.tau * theta_acc;
    theta = theta + c.tau * theta_dot;
  }
  s->x[0] = x;
  s->x[1] = x_dot;
  s->x[2] = theta;
  s->x[3] = theta_dot;
  s->t += 1u;
  PlantStep out;
  cartpole_plant_observe(p, *s, out.observation);
  out.reward = 1.0f;
  out.terminated = fallen(c, *s);
  out.truncated = !out.terminated && s->t >= c.horizon;
  return out;
}

Status cartpole_plant_check_state(const PlantConfig& p, const PlantState& s) {
  const CartPoleConfig& c = p.cartpole;
  for (std::uint32_t d = 0; d < kSize; ++d) {
    if (!is_finite(s.x[d])) return make_error(StatusCode::kNonFinite, "cartpole state must be finite");
  }
  // A state one step past a fall still lies within the observation box.
  if (s.x[0] > 2.0f * c.x_threshold || s.x[0] < -2.0f * c.x_threshold || s.x[2] > 2.0f * c.theta_threshold ||
      s.x[2] < -2.0f * c.theta_threshold) {
    return make_error(StatusCode::kInvalidArgument,
                      "cartpole state must have |x| <= 2 x_threshold and |theta| <= 2 theta_threshold");
  }
  if (s.t > c.horizon) return make_error(StatusCode::kInvalidArgument, "cartpole state is past its horizon");
  return ok_status();
}

// x, x_dot, theta, theta_dot in that order; the pendulum's box does not
// apply to it.
void cartpole_plant_synthetic(const PlantConfig& p, const ProbeBox&, Rng& rng, float* observation) {
  const CartPoleConfig& c = p.cartpole;
  observation[0] = rng_uniform(rng, -c.x_threshold, c.x_threshold);
  observation[1] = rng_uniform(rng, -c.probe_speed, c.probe_speed);
  observation[2] = rng_uniform(rng, -c.theta_threshold, c.theta_threshold);
  observation[3] = rng_uniform(rng, -c.probe_speed, c.probe_speed);
}

}  // namespace

const PlantOps kCartPolePlant = {"cartpole",
                                   cartpole_plant_validate,
                                   cartpole_plant_spec,
                                   cartpole_plant_reset,
                                   cartpole_plant_observe,
                                   cartpole_plant_step,
                                   cartpole_plant_check_state,
                                   cartpole_plant_synthetic};

}  // namespace nasdqn
