// MountainCar-v0 as a table entry (nasdqn/mountain_car.h): its state is the
// observation (position, velocity), every step rewards -1, reaching the
// flag terminates and the horizon truncates.
#include "checks.h"
#include "nasdqn/dmath.h"
#include "nasdqn/mountain_car.h"
#include "plant_table.h"

namespace nasdqn {
namespace {

constexpr std::uint32_t kSize = 2;

Status mountain_car_plant_validate(const PlantConfig& p) {
  const MountainCarConfig& c = p.mountain_car;
  NASDQN_RETURN_IF_ERROR(check_finite(c.min_position, "mountaincar.min_position must be finite"));
  NASDQN_RETURN_IF_ERROR(check_finite(c.max_position, "mountaincar.max_position must be finite"));
  if (!(c.min_position < c.max_position)) {
    return make_error(StatusCode::kInvalidArgument, "mountaincar.min_position must be below mountaincar.max_position");
  }
  NASDQN_RETURN_IF_ERROR(check_positive(c.max_speed, "mountaincar.max_speed must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.goal_position, c.min_position, c.max_position,
                                        "mountaincar.goal_position must lie within [min_position, max_position]"));
  NASDQN_RETURN_IF_ERROR(check_finite(c.goal_velocity, "mountaincar.goal_velocity must be finite"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.force, "mountaincar.force must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.gravity, "mountaincar.gravity must be finite and >= 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.init_low, c.min_position, c.max_position,
                                        "mountaincar.init_low must lie within [min_position, max_position]"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.init_high, c.init_low, c.max_position,
                                        "mountaincar.init_high must lie within [init_low, max_position]"));
  if (c.horizon == 0u) return make_error(StatusCode::kInvalidArgument, "mountaincar.horizon must be >= 1");
  return ok_status();
}

PlantSpec mountain_car_plant_spec(const PlantConfig& p) {
  const MountainCarConfig& c = p.mountain_car;
  PlantSpec s;
  s.name = "mountaincar";
  s.observation_names = "position,velocity";
  s.observation_size = kSize;
  s.action_count = 3;
  s.state_size = kSize;
  // Gymnasium's observation space: the clipping bounds.
  s.observation_low[0] = c.min_position;
  s.observation_high[0] = c.max_position;
  s.observation_low[1] = -c.max_speed;
  s.observation_high[1] = c.max_speed;
  s.safe_action = 1;  // no push
  s.reward_min = -1.0f;
  s.reward_max = -1.0f;
  s.horizon = c.horizon;
  s.gymnasium_id = "MountainCar-v0";
  s.solved_return = -110.0f;  // gymnasium/envs/__init__.py
  return s;
}

PlantState mountain_car_plant_reset(const PlantConfig& p, Rng& rng) {
  PlantState s;
  s.x[0] = rng_uniform(rng, p.mountain_car.init_low, p.mountain_car.init_high);
  s.x[1] = 0.0f;
  s.t = 0;
  return s;
}

void mountain_car_plant_observe(const PlantConfig&, const PlantState& s, float* observation) {
  for (std::uint32_t d = 0; d < kSize; ++d) observation[d] = s.x[d];
}

float clip(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

PlantStep mountain_car_plant_step(const PlantConfig& p, PlantState* s, std::uint32_t action) {
  const MountainCarConfig& c = p.mountain_car;
  float position = s->x[0], velocity = s->x[1];
  // Gymnasium's expressions in its order of operations.
  const float push = static_cast<float>(static_cast<int>(action) - 1) * c.force;
  velocity = velocity + (push + dmath::cos(3.0f * position) * (-c.gravity));
  velocity = clip(velocity, -c.max_speed, c.max_speed);
  position = position + velocity;
  position = clip(position, c.min_position, c.max_position);
  if (position == c.min_position && velocity < 0.0f) velocity = 0.0f;
  s->x[0] = position;
  s->x[1] = velocity;
  s->t += 1u;
  PlantStep out;
  mountain_car_plant_observe(p, *s, out.observation);
  out.reward = -1.0f;
  out.terminated = position >= c.goal_position && velocity >= c.goal_velocity;
  out.truncated = !out.terminated && s->t >= c.horizon;
  return out;
}

Status mountain_car_plant_check_state(const PlantConfig& p, const PlantState& s) {
  const MountainCarConfig& c = p.mountain_car;
  if (!is_finite(s.x[0]) || !is_finite(s.x[1])) {
    return make_error(StatusCode::kNonFinite, "mountaincar state must be finite");
  }
  if (s.x[0] < c.min_position || s.x[0] > c.max_position || s.x[1] < -c.max_speed || s.x[1] > c.max_speed) {
    return make_error(StatusCode::kInvalidArgument,
                      "mountaincar state must lie within [min_position, max_position] x [-max_speed, max_speed]");
  }
  if (s.t > c.horizon) return make_error(StatusCode::kInvalidArgument, "mountaincar state is past its horizon");
  return ok_status();
}

// Uniform over the observation box; the pendulum's probe box does not apply.
void mountain_car_plant_synthetic(const PlantConfig& p, const ProbeBox&, Rng& rng, float* observation) {
  const MountainCarConfig& c = p.mountain_car;
  observation[0] = rng_uniform(rng, c.min_position, c.max_position);
  observation[1] = rng_uniform(rng, -c.max_speed, c.max_speed);
}

}  // namespace

const PlantOps kMountainCarPlant = {"mountaincar",
                                    mountain_car_plant_validate,
                                    mountain_car_plant_spec,
                                    mountain_car_plant_reset,
                                    mountain_car_plant_observe,
                                    mountain_car_plant_step,
                                    mountain_car_plant_check_state,
                                    mountain_car_plant_synthetic};

}  // namespace nasdqn
