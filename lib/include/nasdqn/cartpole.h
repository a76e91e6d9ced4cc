// CartPole-v1 (Barto, Sutton and Anderson 1983, as Gymnasium's
// gymnasium/envs/classic_control/cartpole.py steps it), the second built-in
// plant: a pole hinged on a cart that is pushed left or right.
//
//   F      = +force (action 1) or -force (action 0)
//   temp   = (F + m_p l theta_dot^2 sin theta) / M,          M = m_c + m_p
//   theta_acc = (g sin theta - cos theta temp) / (l (4/3 - m_p cos^2 theta / M))
//   x_acc  = temp - m_p l theta_acc cos theta / M
//   explicit Euler: x += tau x_dot, x_dot += tau x_acc,
//                   theta += tau theta_dot, theta_dot += tau theta_acc
//   (semi_implicit: the velocities first, then the positions from them)
//
// l is half the pole's length. The episode terminates, after the update,
// when |x| > x_threshold or |theta| > theta_threshold; the reward is +1 on
// every step, the terminating one included; `horizon` steps truncate it.
// The observation is the state (x, x_dot, theta, theta_dot); the start
// state is U(-init_range, init_range) on all four, drawn in that order. The
// state is float and the library's own sin and cos step it, so a trajectory
// is the same on every target; Gymnasium keeps float64 (the drift between
// the two is measured in tests/test_cartpole.cpp and lib/README.md).
#pragma once

#include <cstdint>

namespace nasdqn {

struct CartPoleConfig {
  float gravity = 9.8f;         // g, m/s^2
  float cart_mass = 1.0f;       // m_c, kg
  float pole_mass = 0.1f;       // m_p, kg
  float half_length = 0.5f;     // l, m: half the pole's length
  float force = 10.0f;          // N, the push of either action
  float tau = 0.02f;            // s per step
  bool semi_implicit = false;   // Gymnasium's "semi-implicit euler" integrator
  float x_threshold = 2.4f;     // m
  // 12 degrees as Gymnasium writes it, 12 * 2 * pi / 360, rounded to float.
  float theta_threshold = static_cast<float>(12.0 * 2.0 * 3.14159265358979323846 / 360.0);
  float init_range = 0.05f;     // the start state's half-width, every component
  std::uint32_t horizon = 500;  // CartPole-v1's time limit
  // The synthetic states of the Q-drift probes and distillation: x and theta
  // uniform within their thresholds, both velocities within +-probe_speed.
  float probe_speed = 2.0f;
};

}  // namespace nasdqn
