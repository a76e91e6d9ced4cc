#include "nasdqn/mcu_profile.h"

#include "golden_run.h"

namespace nasdqn {

TrainerConfig mcu_profile_config(std::uint32_t agent_index) {
  TrainerConfig c;
  apply_golden_agent(c, agent_index, FixedShapes{mcu_fixed_small(), mcu_fixed_medium(), mcu_fixed_large()});
  // Fixed agents ignore `space` (their storage follows from fixed_arch
  // alone); it is set for all five so that the configs differ only in agent.
  c.space = mcu_search_space();
  c.probe_states = kMcuProbeStates;
  c.dqn.batch_size = kMcuBatchSize;
  c.dqn.replay_capacity = kMcuReplayCapacity;
  c.dqn.learning_starts = kMcuLearningStarts;
  if (agent_index == kMcuGrowAgentIndex) {
    // The profile's grow is grow's defaults on its own ladder, not the
    // golden scenario's short checks.
    c.grow = GrowConfig{};
    c.grow.ladder = mcu_grow_ladder();
  }
  return c;
}

TrainerConfig mcu_golden_config(std::uint32_t agent_index) {
  TrainerConfig c = mcu_profile_config(agent_index);
  // golden_config()'s schedule, so the run switches architectures (weight
  // transfer, Q drift, pruning) within a few seconds of emulated time.
  apply_golden_schedule(c);
  return c;
}

namespace {
std::size_t largest_storage(TrainerConfig (*config_of)(std::uint32_t)) {
  std::size_t most = 0;
  for (std::uint32_t a = 0; a < kMcuGoldenAgentCount; ++a) {
    std::size_t bytes = 0;
    if (trainer_storage_bytes(config_of(a), &bytes).ok() && bytes > most) most = bytes;
  }
  return most;
}
}  // namespace

std::size_t mcu_storage_bytes() { return largest_storage(mcu_profile_config); }

std::size_t mcu_golden_storage_bytes() { return largest_storage(mcu_golden_config); }

Status mcu_golden_run_agent(std::uint32_t agent_index, void* storage, std::size_t storage_bytes,
                            GoldenAgentResult* out) {
  if (agent_index >= kMcuGoldenAgentCount) {
    return make_error(StatusCode::kInvalidArgument, "mcu golden agent index must be 0..4");
  }
  return golden_run_config(mcu_golden_config(agent_index), storage, storage_bytes, out);
}

Status mcu_golden_hash(void* storage, std::size_t storage_bytes, GoldenAgentResult* results,
                       std::uint64_t* hash) {
  if (results == nullptr || hash == nullptr) {
    return make_error(StatusCode::kInvalidArgument, "mcu_golden_hash needs results and hash");
  }
  for (std::uint32_t a = 0; a < kMcuGoldenAgentCount; ++a) {
    NASDQN_RETURN_IF_ERROR(mcu_golden_run_agent(a, storage, storage_bytes, &results[a]));
  }
  *hash = golden_combined_hash(results, kMcuGoldenAgentCount);
  return ok_status();
}

}  // namespace nasdqn
