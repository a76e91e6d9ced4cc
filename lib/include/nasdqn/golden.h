// The fixed golden scenario: a short training run of each of nine agents
// (the paper's five, NAS-DQN with the preserve+distill transfer, grow, race
// and random-race) whose
// every output is hashed from float bit patterns. The tests, the
// host app's `selftest` and the cross-target checks all run this same code,
// so one 64-bit value says whether a build computes exactly what the
// reference build computes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/status.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// nas, random, small, medium, large, nas-fp, grow, race, random-race. Each
// new agent comes last so the lines before it in
// tests/golden/golden_scenario.txt stay as they were.
constexpr std::uint32_t kGoldenAgentCount = 9;
constexpr std::uint32_t kGoldenEpisodes = 9;
constexpr std::uint32_t kGoldenMaxDecisions = 9;

// "nas", "random", "small", "medium", "large", "nas-fp", "grow", "race",
// "random-race".
const char* golden_agent_name(std::uint32_t agent_index);

// The scenario's configuration for one agent: the paper's pendulum and
// learner with a short horizon (40 steps), batch 8, replay 400, learning
// from 50 transitions, M = 3 episodes, 9 episodes, seed 3. nas-fp caps its
// distillation at 40 steps (checked every 10): the scenario exercises the
// code path on every target, including the emulated Cortex-M4F, in seconds.
// grow climbs a three-rung ladder from the small network (2x32 -> 2x64 ->
// 3x64 on the host), checking every 3 episodes on 4 start states. race and
// random-race race two challengers beside the incumbent over the paper's
// space, evaluating every 3 episodes on 4 start states and distilling each
// nominee for at most 40 steps.
//
// On PlantKind::kCartPole the same agents and schedule train CartPole-v1
// with its horizon cut to 40 steps (tests/golden/cartpole_golden.txt);
// the combined golden hash is the pendulum's alone.
TrainerConfig golden_config(std::uint32_t agent_index, PlantKind plant = PlantKind::kPendulum);

struct GoldenAgentResult {
  float returns[kGoldenEpisodes] = {};
  std::uint16_t arch_per_episode[kGoldenEpisodes] = {};
  std::uint32_t decisions = 0;
  std::uint32_t switches = 0;
  // Every EpisodeRecord field but mean_loss: a diagnostic added after the
  // hashes were fixed, left out so that they did not move.
  std::uint64_t episodes_hash = 0;
  std::uint64_t decisions_hash = 0;  // every DecisionRecord field
  std::uint64_t weights_hash = 0;    // final online then target network
  std::uint64_t hash = 0;            // the three above combined
};

// How a golden run drives the trainer: trainer_step on the built-in plant,
// or trainer_act / trainer_tell with the pendulum stepped outside the
// trainer as a caller's plant would be (its own reset stream, drawn from the
// environment stream of the same seed). Both give the same bits.
enum class GoldenDriver : std::uint8_t {
  kStep = 0,
  kActTell = 1,
};

// Bytes of storage that golden_run_agent needs for any agent index and
// plant.
std::size_t golden_storage_bytes();

// Runs one agent of the scenario in `storage` (64-byte aligned).
Status golden_run_agent(std::uint32_t agent_index, void* storage, std::size_t storage_bytes,
                        GoldenAgentResult* out, GoldenDriver driver = GoldenDriver::kStep,
                        PlantKind plant = PlantKind::kPendulum);

// The scenario's single hash over the results of all agents in order.
std::uint64_t golden_combined_hash(const GoldenAgentResult* results, std::uint32_t count);

}  // namespace nasdqn
