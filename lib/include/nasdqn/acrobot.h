// Acrobot-v1 (Sutton 1996; Sutton and Barto's book, as Gymnasium's
// gymnasium/envs/classic_control/acrobot.py steps it): two links hanging
// from a pivot, torque at the joint between them only; the free end must
// swing up above the pivot by a link's length.
//
//   state s = (theta1, theta2, dtheta1, dtheta2), a torque in {-1, 0, +1}
//   one classic RK4 step of ds/dt over [0, dt], the torque held constant:
//     d1   = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos theta2) + I1 + I2
//     d2   = m2 (lc2^2 + l1 lc2 cos theta2) + I2
//     phi2 = m2 lc2 g cos(theta1 + theta2 - pi/2)
//     phi1 = -m2 l1 lc2 dtheta2^2 sin theta2 - 2 m2 l1 lc2 dtheta2 dtheta1 sin theta2
//            + (m1 lc1 + m2 l1) g cos(theta1 - pi/2) + phi2
//     ddtheta2 = (a + d2/d1 phi1 - m2 l1 lc2 dtheta1^2 sin theta2 - phi2)
//                / (m2 lc2^2 + I2 - d2^2/d1)          ("book"; nips drops the
//                                                       dtheta1^2 term)
//     ddtheta1 = -(d2 ddtheta2 + phi1) / d1
//   then both angles wrapped into [-pi, pi], dtheta1 clipped to
//   +-max_vel_1, dtheta2 to +-max_vel_2.
//
// Terminated when -cos theta1 - cos(theta1 + theta2) > 1; the reward is -1
// per step and 0 on the terminal one; `horizon` steps truncate. The
// observation is (cos theta1, sin theta1, cos theta2, sin theta2, dtheta1,
// dtheta2); the start state is U(-init_range, init_range) on all four, in
// that order. The state is float and the library's own sin and cos step it;
// Gymnasium keeps float64 (the drift is measured in tests/test_acrobot.cpp).
#pragma once

#include <cstdint>

namespace nasdqn {

struct AcrobotConfig {
  float dt = 0.2f;              // s per step (one RK4 step)
  float link_length_1 = 1.0f;   // l1, m (the second link's length only draws it)
  float link_mass_1 = 1.0f;     // m1, kg
  float link_mass_2 = 1.0f;     // m2, kg
  float link_com_1 = 0.5f;      // lc1, m: the first link's centre of mass
  float link_com_2 = 0.5f;      // lc2, m
  float link_moi = 1.0f;        // I1 = I2, kg m^2
  float max_vel_1 = 4.0f * 3.14159265f;  // rad/s, Gymnasium's 4 pi
  float max_vel_2 = 9.0f * 3.14159265f;  // rad/s, 9 pi
  float torque = 1.0f;          // N m: actions 0, 1, 2 apply -torque, 0, +torque
  float gravity = 9.8f;         // m/s^2
  bool nips = false;            // Gymnasium's "nips" dynamics instead of the book's
  float init_range = 0.1f;      // the start state's half-width, every component
  std::uint32_t horizon = 500;  // Acrobot-v1's time limit
};

}  // namespace nasdqn
