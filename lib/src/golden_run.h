// The golden scenario's hashing run, shared by the scenario (golden.cpp) and
// the microcontroller profile (mcu_profile.cpp) so that both hash exactly the
// same fields in the same order.
#pragma once

#include <cstddef>

#include "nasdqn/golden.h"
#include "nasdqn/status.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Trains `config` to the end in `storage` (64-byte aligned) with a sink that
// hashes every EpisodeRecord and DecisionRecord, then hashes the final online
// and target networks. Episode returns and architectures are kept for the
// first kGoldenEpisodes episodes. The Trainer lives on the caller's stack.
Status golden_run_config(const TrainerConfig& config, void* storage, std::size_t storage_bytes,
                         GoldenAgentResult* out);

}  // namespace nasdqn
