// The operations of the agents that train one network in the pool
// (agent_pool.cpp), which grow reuses for its learning and its networks,
// and the empty operations of agents without a state of their own.
// Internal to the library.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bytes.h"
#include "nasdqn/trainer.h"

// Each is named after its field of AgentOps, in a namespace whose name ends
// in _agent: the Cortex-M stack analysis resolves the table's indirect calls
// by that (platform/cortex-m/stack_config.sh).
namespace nasdqn {
namespace pool_agent {

void start(Trainer& trainer);
DqnLearnResult learn(Trainer& trainer);
void sync_targets(Trainer& trainer);
bool params_finite(const Trainer& trainer);
// The online network, or after a final update that switched the one it
// replaced (config.final_architecture_update).
MlpView deployed(const Trainer& trainer);
// Online and target network, then a finished run's deployed one.
std::size_t stored_params(const Trainer& staged);
void write_params(const Trainer& trainer, ByteWriter& w);
void read_params(Trainer& staged, const ArchConfig& arch, ByteReader& r);
std::size_t capacity_params(const TrainerConfig& config, std::size_t max_params);

std::uint32_t candidate_count_none(const Trainer& trainer);
TrainerCandidate candidate_none(const Trainer& trainer, std::uint32_t k);
float random_return_none(const Trainer& trainer);
void write_state_none(const Trainer& trainer, ByteWriter& w);
void read_state_none(Trainer& staged, ByteReader& r);
const char* check_state_none(const Trainer& staged);

}  // namespace pool_agent
}  // namespace nasdqn
