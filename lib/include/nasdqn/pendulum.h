// The paper's inverted pendulum (section 2.1), stepped in float with the
// library's own sin/cos.
//
//   omega' = clip(omega + (g/l sin(theta) + tau/(m l^2)) dt, -w_max, w_max)
//   theta' = wrap(theta + omega' dt) into (-pi, pi]
//   obs    = (cos theta, sin theta, omega)
//   tau    = (a - 1) * tau_max,  a in {0, 1, 2}
//   R_t    = cos(theta_t) - lambda tau_t^2   (state *before* the step)
//
// theta is the angle from upright; the episode ends after `horizon` steps.
#pragma once

#include <cstdint>

#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace nasdqn {

constexpr int kObservationSize = 3;
constexpr int kActionCount = 3;

struct PendulumConfig {
  float gravity = 9.8f;        // g, m/s^2
  float mass = 1.0f;           // m, kg
  float length = 1.0f;         // l, m
  float dt = 0.02f;            // integration step, s
  float max_speed = 8.0f;      // omega_max, rad/s (saturation)
  float max_torque = 2.0f;     // tau_max, N m
  float torque_cost = 0.001f;  // lambda in the reward
  std::uint32_t horizon = 200; // T, steps per episode
  // Initial state: theta0 ~ U(-init_theta, init_theta), omega0 ~ U(-init_omega,
  // init_omega). The paper's balance task starts near upright.
  float init_theta = 0.1f;     // rad, >= 0
  float init_omega = 0.1f;     // rad/s, >= 0
};

struct PendulumState {
  float theta = 0.0f;      // rad, in (-pi, pi]
  float omega = 0.0f;      // rad/s, in [-max_speed, max_speed]
  std::uint32_t t = 0;     // steps taken in this episode
};

struct PendulumStep {
  float observation[kObservationSize];  // of the state after the step
  float reward;                         // of the state before the step
  bool done;                            // t reached the horizon
};

// Checks every field: finite, positive where physical, horizon >= 1.
Status pendulum_validate(const PendulumConfig& config);

// Draws theta0, omega0 from the config's ranges (theta first, then omega).
PendulumState pendulum_reset(const PendulumConfig& config, Rng& env_rng);

// An explicit state: theta is wrapped into (-pi, pi]; omega must lie within
// +-max_speed. Non-finite values are kNonFinite.
Status pendulum_set_state(const PendulumConfig& config, float theta, float omega,
                          PendulumState* state);

void pendulum_observe(const PendulumState& state, float observation[kObservationSize]);

// One step. An action outside {0,1,2}, a non-finite state or an episode that
// is already over is an error and leaves *state untouched.
Status pendulum_step(const PendulumConfig& config, PendulumState* state,
                     std::uint32_t action, PendulumStep* out);

// Unchecked version for the training hot path, whose inputs were validated
// at init (action from argmax or rng_below(3), state from the plant itself).
PendulumStep pendulum_step_unchecked(const PendulumConfig& config,
                                     PendulumState* state, std::uint32_t action);

// Wraps an angle into (-pi, pi] with the float value of pi.
float wrap_angle(float theta);

}  // namespace nasdqn
