// The greedy rollouts that grow's check and the race's evaluation judge a
// network by: fixed start states drawn once from the grow-evaluation
// stream, so every network a run compares meets the same states (common
// random numbers), and none of them are the report's. Internal to the
// trainer.
#pragma once

#include <cstdint>

#include "nasdqn/policy.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Refuses a plant the library cannot step (an external one): the agents
// that judge networks by these rollouts (`agent`: "grow", "race") need a
// simulator, which a plant over a wire or a pipe is not.
Status check_rollouts_possible(const TrainerConfig& config, const char* agent_message);

// Draws `count` start states (each the plant's state_size floats, into
// `starts`) from the grow-evaluation stream of config.seed, and returns the
// mean return of uniformly random actions from them, drawn after them in
// the same stream, each episode until the plant ends it.
float draw_check_starts(const TrainerConfig& config, std::uint32_t count, float* starts);

// Greedy rollouts of `net` from the `count` start states, in order, with
// the trainer's workspace as the policy's scratch.
ReturnStats evaluate_from_starts(const Trainer& trainer, const MlpView& net, const float* starts,
                                 std::uint32_t count);

}  // namespace nasdqn
