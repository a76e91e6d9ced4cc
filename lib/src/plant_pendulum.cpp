// The paper's pendulum as a table entry: its state is (theta, omega), its
// observation (cos theta, sin theta, omega), its horizon a time limit.
#include <limits>

#include "checks.h"
#include "nasdqn/dmath.h"
#include "plant_table.h"

namespace nasdqn {
namespace {

PendulumState unpack(const PlantState& s) {
  PendulumState p;
  p.theta = s.x[0];
  p.omega = s.x[1];
  p.t = s.t;
  return p;
}

PlantState pack(const PendulumState& p) {
  PlantState s;
  s.x[0] = p.theta;
  s.x[1] = p.omega;
  s.t = p.t;
  return s;
}

Status pendulum_plant_validate(const PlantConfig& c) { return pendulum_validate(c.pendulum); }

PlantSpec pendulum_plant_spec(const PlantConfig& c) {
  PlantSpec s;
  s.name = "pendulum";
  s.observation_names = "cos_theta,sin_theta,omega";
  s.observation_size = static_cast<std::uint32_t>(kObservationSize);
  s.action_count = static_cast<std::uint32_t>(kActionCount);
  s.state_size = 2;
  const float bound[3] = {1.0f, 1.0f, c.pendulum.max_speed};
  for (std::uint32_t d = 0; d < 3u; ++d) {
    s.observation_low[d] = -bound[d];
    s.observation_high[d] = bound[d];
  }
  s.safe_action = 1;  // tau = (a - 1) tau_max = 0
  // cos(theta) - lambda tau^2: at most 1, at least -1 - lambda tau_max^2.
  const float tau = c.pendulum.max_torque;
  s.reward_max = 1.0f;
  s.reward_min = -1.0f - c.pendulum.torque_cost * (tau * tau);
  s.horizon = c.pendulum.horizon;
  s.solved_return = std::numeric_limits<float>::quiet_NaN();  // judged against its optimum
  return s;
}

PlantState pendulum_plant_reset(const PlantConfig& c, Rng& rng) { return pack(pendulum_reset(c.pendulum, rng)); }

void pendulum_plant_observe(const PlantConfig&, const PlantState& s, float* observation) {
  pendulum_observe(unpack(s), observation);
}

PlantStep pendulum_plant_step(const PlantConfig& c, PlantState* s, std::uint32_t action) {
  PendulumState p = unpack(*s);
  const PendulumStep out = pendulum_step_unchecked(c.pendulum, &p, action);
  *s = pack(p);
  PlantStep r;
  for (int d = 0; d < kObservationSize; ++d) r.observation[d] = out.observation[d];
  r.reward = out.reward;
  r.terminated = false;
  r.truncated = out.done;
  return r;
}

Status pendulum_plant_check_state(const PlantConfig& c, const PlantState& s) {
  const float theta = s.x[0], omega = s.x[1];
  if (!is_finite(theta) || !is_finite(omega)) {
    return make_error(StatusCode::kNonFinite, "pendulum state must be finite");
  }
  // wrap_angle keeps theta in (-pi, pi]; 3.2 leaves room for float(pi).
  if (omega > c.pendulum.max_speed || omega < -c.pendulum.max_speed || theta > 3.2f || theta < -3.2f) {
    return make_error(StatusCode::kInvalidArgument, "pendulum state must have |theta| <= pi and |omega| <= max_speed");
  }
  if (s.t > c.pendulum.horizon) {
    return make_error(StatusCode::kInvalidArgument, "pendulum state is past its horizon");
  }
  return ok_status();
}

// theta first, then omega, observed: the Q-drift probes' and distillation's
// box draws.
void pendulum_plant_synthetic(const PlantConfig&, const ProbeBox& box, Rng& rng, float* observation) {
  const float theta = rng_uniform(rng, -box.theta, box.theta);
  const float omega = rng_uniform(rng, -box.omega, box.omega);
  observation[0] = dmath::cos(theta);
  observation[1] = dmath::sin(theta);
  observation[2] = omega;
}

}  // namespace

const PlantOps kPendulumPlant = {"pendulum",
                                   pendulum_plant_validate,
                                   pendulum_plant_spec,
                                   pendulum_plant_reset,
                                   pendulum_plant_observe,
                                   pendulum_plant_step,
                                   pendulum_plant_check_state,
                                   pendulum_plant_synthetic};

}  // namespace nasdqn
