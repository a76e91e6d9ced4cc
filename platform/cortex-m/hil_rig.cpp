#include "hil_rig.h"

namespace hil {
namespace {

constexpr float kPeriod = 0.02f;  // s

// U[0, 1) with 24 random bits: exact in float.
float uniform01(Rig* rig) {
  std::uint32_t x = rig->noise;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  rig->noise = x;
  return static_cast<float>(x >> 8) * (1.0f / 16777216.0f);
}

void read_sensors(const Rig& rig, float* reading) {
  reading[0] = rig.angle;
  reading[1] = rig.speed;
}

}  // namespace

void rig_seed(Rig* rig, std::uint32_t seed) { rig->noise = seed != 0u ? seed : 0x9E3779B9u; }

void rig_reset(Rig* rig, float* reading) {
  rig->angle = 2.0f * uniform01(rig) - 1.0f;
  rig->speed = 0.0f;
  rig->period = 0;
  read_sensors(*rig, reading);
}

RigStep rig_apply(Rig* rig, std::uint32_t action, float* reading) {
  const float voltage = static_cast<float>(action) - 1.0f;
  const float acceleration = 8.0f * voltage - 2.0f * rig->speed;
  float speed = rig->speed + kPeriod * acceleration;
  speed = speed > kMaxSpeed ? kMaxSpeed : (speed < -kMaxSpeed ? -kMaxSpeed : speed);
  rig->speed = speed;
  rig->angle = rig->angle + kPeriod * speed;
  rig->period += 1u;
  read_sensors(*rig, reading);
  RigStep out;
  const float cost = rig->angle * rig->angle / 9.0f;
  out.reward = cost > 1.0f ? -1.0f : -cost;
  out.terminated = rig->angle > kLimit || rig->angle < -kLimit;
  out.truncated = !out.terminated && rig->period >= kHorizon;
  return out;
}

}  // namespace hil
