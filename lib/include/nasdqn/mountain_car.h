// MountainCar-v0 (Moore 1990, as Gymnasium's
// gymnasium/envs/classic_control/mountain_car.py steps it): an underpowered
// car in a valley that must rock back and forth to reach the flag on the
// right hill.
//
//   v <- clip(v + (a - 1) force + cos(3 p) (-gravity), -max_speed, max_speed)
//   p <- clip(p + v, min_position, max_position)
//   v <- 0 when p = min_position and v < 0 (an inelastic wall)
//
// Actions 0 (push left), 1 (none), 2 (push right). The episode terminates
// when p >= goal_position and v >= goal_velocity; every step rewards -1;
// `horizon` steps truncate it. The observation is the state (p, v); the
// start state is p ~ U(init_low, init_high), v = 0. The state is float and
// the library's own cos steps it; Gymnasium keeps float64 (the difference
// is measured in tests/test_mountain_car.cpp).
#pragma once

#include <cstdint>

namespace nasdqn {

struct MountainCarConfig {
  float min_position = -1.2f;   // the left wall
  float max_position = 0.6f;    // the right end
  float max_speed = 0.07f;      // |v| limit
  float goal_position = 0.5f;   // the flag
  float goal_velocity = 0.0f;   // the speed the car must have at the flag
  float force = 0.001f;         // the push of actions 0 and 2
  float gravity = 0.0025f;      // the slope's pull, times cos(3 p)
  float init_low = -0.6f;       // the start position's range
  float init_high = -0.4f;
  std::uint32_t horizon = 200;  // MountainCar-v0's time limit
};

}  // namespace nasdqn
