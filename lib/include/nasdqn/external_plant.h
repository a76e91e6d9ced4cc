// A plant outside the library: a rig behind a serial port, a simulator in
// another process. The library cannot step it, so it is only its
// description: the sizes, box, safe action, reward range and time limit
// every built-in plant's PlantSpec gives, plus the box synthetic states are
// drawn from (the Q-drift probes and distillation's draws). A trainer on
// it is driven by trainer_act / trainer_tell alone; trainer_step does
// nothing, and the agents that compare networks by simulated rollouts
// (grow, race) and policy_evaluate refuse it.
#pragma once

#include <cstdint>

#include "nasdqn/plant_limits.h"

namespace nasdqn {

struct ExternalPlantConfig {
  std::uint32_t observation_size = 1;  // 1..kMaxObservationSize
  std::uint32_t action_count = 2;      // 2..kMaxActionCount
  // The box of observations the plant can produce, per component below
  // observation_size (low < high; the rest must be 0). What a deployed
  // policy's check accepts, widened by its tolerance. The largest float
  // stands for an unbounded side (the finiteness check alone applies).
  float low[kMaxObservationSize] = {-3.40282347e+38f};
  float high[kMaxObservationSize] = {3.40282347e+38f};
  // Where synthetic states are drawn, U(probe_low[d], probe_high[d]) per
  // component in order (finite, low <= high; the rest 0): states the plant
  // visits, so that the probes measure what a switch does where it matters.
  float probe_low[kMaxObservationSize] = {-1.0f};
  float probe_high[kMaxObservationSize] = {1.0f};
  std::uint32_t safe_action = 0;  // answered for a refused reading; below action_count
  float reward_min = -1.0f;       // per step, finite, <= reward_max
  float reward_max = 1.0f;
  std::uint32_t horizon = 1000;   // the longest episode, steps (>= 1)
  // The mean return that counts as solving it (a Gymnasium environment's
  // reward_threshold), for the report; the lowest float: none declared.
  float solved_return = -3.40282347e+38f;
};

}  // namespace nasdqn
