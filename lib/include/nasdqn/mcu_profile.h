// The microcontroller profile: one search space and one set of memory knobs
// sized so that the trainer, its storage block, the stack and a firmware's
// own data fit in 128 KiB of RAM (a Cortex-M4F class part). Host and
// firmware share these definitions, so the host computes, and the tests pin,
// the exact bits a microcontroller produces (platform/cortex-m runs the same
// golden run under qemu-system-arm and must print the same hash).
//
// Memory of the profile: the storage block (trainer_footprint; identical on
// every target because it holds floats and fixed-layout transitions only;
// its total is kMcuStorageBytes, pinned by tests/test_mcu_profile.cpp), plus
// the Trainer and the stack. The measured sizes (the Trainer's bss share,
// the reference firmware's worst-case stack) are in tests/golden/size.txt,
// written by tools/update-size; `nasdqn footprint` prints the block's parts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/golden.h"
#include "nasdqn/search_space.h"
#include "nasdqn/status.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// The RAM the profile is sized for and the split the firmware uses: the
// storage block, the Trainer and kMcuStackReserveBytes of stack must fit,
// with the rest left to the firmware's own data (checked by
// tests/test_mcu_profile.cpp on the host and by the linker script of
// platform/cortex-m on the target).
constexpr std::size_t kMcuRamBudgetBytes = 128u * 1024u;
constexpr std::size_t kMcuStackReserveBytes = 8u * 1024u;

// The knobs that set the memory (see trainer_footprint):
// replay 1,500 transitions x 32 B = 48,000 B (the largest item); minibatch
// 32 (batch activations grow linearly with it); 16 Q-drift probes.
constexpr std::uint32_t kMcuReplayCapacity = 1500;
constexpr std::uint32_t kMcuBatchSize = 32;
constexpr std::uint32_t kMcuProbeStates = 16;
// Updates begin once D holds this many transitions. Must not exceed what a
// switch keeps (25% of 1,500 = 375), or learning would stall after every
// switch until the ring refills.
constexpr std::uint32_t kMcuLearningStarts = 256;

// Exact storage block of every agent of the profile (the largest network,
// 2x32, has 1,283 parameters). A firmware sizes its static array with it;
// the tests check that trainer_storage_bytes() agrees.
constexpr std::size_t kMcuStorageBytes = 101632;

// L in {1, 2}, U in {8, 16, 32}, sigma in {ReLU, tanh, LeakyReLU}: 18
// configurations, index 0 is 1x8-relu, 17 is 2x32-lrelu.
constexpr SearchSpace mcu_search_space() {
  constexpr std::uint16_t kLayers[] = {1, 2};
  constexpr std::uint16_t kUnits[] = {8, 16, 32};
  constexpr Activation kActs[] = {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu};
  return cartesian_search_space(kLayers, 2, kUnits, 3, kActs, 3);
}

// The paper's fixed baselines carried over to the MCU space: the smallest
// and the largest ReLU networks of the space (as 2x32 and 4x128 are in the
// paper's), and between them 2x16, the configuration nearest the geometric
// mean of their parameter counts (59, 387, 1,283 parameters).
constexpr ArchConfig mcu_fixed_small() { return ArchConfig{1, 8, Activation::kRelu}; }
constexpr ArchConfig mcu_fixed_medium() { return ArchConfig{2, 16, Activation::kRelu}; }
constexpr ArchConfig mcu_fixed_large() { return ArchConfig{2, 32, Activation::kRelu}; }

// grow on the profile: the space tops out at 2x32, so its own ladder of
// exact ReLU steps, 1x8 -> 1x16 -> 2x16 -> 2x32 (59 to 1,283 parameters).
constexpr ArchLadder mcu_grow_ladder() {
  ArchLadder l{};
  const ArchConfig rungs[] = {{1, 8, Activation::kRelu},
                              {1, 16, Activation::kRelu},
                              {2, 16, Activation::kRelu},
                              {2, 32, Activation::kRelu}};
  for (const ArchConfig& c : rungs) l.rungs[l.size++] = c;
  return l;
}

// mcu_profile_config's index of grow (golden.h's index of the agent).
constexpr std::uint32_t kMcuGrowAgentIndex = 6;

// Exact storage block of the profile's grow agent: the profile's block,
// one kept network per rung (1,844 floats) and its 30 start states. It fits
// the 128 KiB budget beside the Trainer and the stack reserve
// (tests/test_mcu_profile.cpp).
constexpr std::size_t kMcuGrowStorageBytes = 109440;

// The MCU profile's golden run keeps the paper's five agents (golden.h's
// first five): its storage, and so kMcuStorageBytes, does not include the
// distillation buffers of nas-fp.
constexpr std::uint32_t kMcuGoldenAgentCount = 5;

// The profile for one of the five agents, in golden.h's order (nas, random,
// small, medium, large), or grow (kMcuGrowAgentIndex: mcu_grow_ladder() with
// grow's defaults): mcu_search_space(), the knobs above, and the paper's
// defaults for everything else (horizon 200, 2000 episodes, M = 200).
TrainerConfig mcu_profile_config(std::uint32_t agent_index);

// The profile's golden run: mcu_profile_config with the golden scenario's
// short schedule (seed 3, 9 episodes of 40 steps, M = 3, learning from 50
// transitions, target sync every 25 steps, faster epsilon decays). The
// memory knobs are the profile's, so it needs exactly kMcuStorageBytes.
TrainerConfig mcu_golden_config(std::uint32_t agent_index);

// Largest trainer_storage_bytes() over the five agents of the profile and of
// its golden run (both equal kMcuStorageBytes).
std::size_t mcu_storage_bytes();
std::size_t mcu_golden_storage_bytes();

// One agent of the profile's golden run, hashed exactly as golden_run_agent
// hashes the scenario.
Status mcu_golden_run_agent(std::uint32_t agent_index, void* storage, std::size_t storage_bytes,
                            GoldenAgentResult* out);

// All five agents in order into results[kMcuGoldenAgentCount]; *hash receives
// golden_combined_hash over them (the `golden` line of
// tests/golden/mcu_golden.txt).
Status mcu_golden_hash(void* storage, std::size_t storage_bytes, GoldenAgentResult* results,
                       std::uint64_t* hash);

}  // namespace nasdqn
