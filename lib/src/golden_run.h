// The golden scenario's hashing run, shared by the scenario (golden.cpp) and
// the microcontroller profile (mcu_profile.cpp) so that both hash exactly the
// same fields in the same order.
#pragma once

#include <cstddef>

#include "nasdqn/agents.h"
#include "nasdqn/golden.h"
#include "nasdqn/status.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Trains `config` to the end in `storage` (64-byte aligned) with a sink that
// hashes every EpisodeRecord and DecisionRecord, then hashes the final online
// and target networks. Episode returns and architectures are kept for the
// first kGoldenEpisodes episodes. The Trainer lives on the caller's stack.
Status golden_run_config(const TrainerConfig& config, void* storage, std::size_t storage_bytes,
                         GoldenAgentResult* out, GoldenDriver driver = GoldenDriver::kStep);

// The agents in golden.h's order: nas, random, the fixed small/medium/large
// architectures given, then nas-fp, then grow climbing from `small`, then
// race and random-race over the configuration's space (index 4 and above
// 8: large).
void apply_golden_agent(TrainerConfig& c, std::uint32_t agent_index, const FixedShapes& shapes);

// The golden scenario's short schedule (seed 3, 9 episodes of 40 steps,
// M = 3, learning from 50 transitions, target sync every 25 steps, fast
// epsilon decays): switches, transfers and pruning within a few seconds.
void apply_golden_schedule(TrainerConfig& c);

}  // namespace nasdqn
