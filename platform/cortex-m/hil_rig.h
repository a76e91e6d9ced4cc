// The rig of the hardware-in-the-loop example: a servo turning a load to
// angle 0, simulated in this module as a stand-in for a real one (a motor
// driver and an encoder behind the firmware's own I/O). The library never
// sees it: the control loop (hil_loop.h) reads its sensors and applies
// the action, as it would with the real rig.
//
// One period is 20 ms. The action sets the motor voltage to -1, 0 or +1;
// the load accelerates by 8 u - 2 w (torque constant, viscous friction),
// its speed saturates at 10 rad/s, explicit Euler. The reading is
// (angle, speed); the reward -angle^2 / 9 (at least -1); the episode is
// terminated when the angle passes the limit switches at +-3 rad and
// truncated after kHilHorizon periods. Start angles are U(-1, 1) from the
// rig's own xorshift32, the load at rest. Plain +, -, * and / only, so the
// rig steps to the same bits on every target.
#pragma once

#include <cstdint>

namespace hil {

constexpr std::uint32_t kObservations = 2;  // angle (rad), speed (rad/s)
constexpr std::uint32_t kActions = 3;       // voltage -1, 0, +1
constexpr std::uint32_t kHorizon = 50;      // periods per episode
constexpr float kLimit = 3.0f;              // rad: the limit switches
constexpr float kMaxSpeed = 10.0f;          // rad/s

struct Rig {
  float angle = 0.0f;
  float speed = 0.0f;
  std::uint32_t period = 0;
  std::uint32_t noise = 1;  // xorshift32 state, never 0
};

struct RigStep {
  float reward;
  int terminated;
  int truncated;
};

void rig_seed(Rig* rig, std::uint32_t seed);

// A new episode: the load placed at a random angle, at rest; its reading.
void rig_reset(Rig* rig, float* reading);

// One period with `action` applied; the reading after it.
RigStep rig_apply(Rig* rig, std::uint32_t action, float* reading);

}  // namespace hil
