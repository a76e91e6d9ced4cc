// Prints the golden scenario's results in the format of
// tests/golden/golden_scenario.txt (used by tools/regen-golden).
//   golden_print         the scenario (lib/src/golden.cpp)
//   golden_print --mcu   the microcontroller profile's golden run
//                        (lib/src/mcu_profile.cpp), tests/golden/mcu_golden.txt
//   golden_print --cartpole  the scenario on CartPole-v1, tests/golden/cartpole_golden.txt
//   golden_print --act-cost  the Q-value hashes of the act-cost workload
//                        (platform/cortex-m/act_cost.h), tests/golden/m4_act_cost.txt
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <vector>
#include <string>

#include "../platform/cortex-m/act_cost.h"
#include "hil_loop.h"
#include "nasdqn/mcu_profile.h"
#include "support/golden_text.h"

namespace {
bool run_mcu(nasdqn_test::GoldenRun* out) {
  const std::size_t bytes = nasdqn::mcu_golden_storage_bytes();
  out->count = nasdqn::kMcuGoldenAgentCount;
  void* block = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
  const bool ok = block != nullptr && nasdqn::mcu_golden_hash(block, bytes, out->agents, &out->combined).ok();
  std::free(block);
  return ok;
}

// golden_text() with the MCU file's own two header lines.
std::string mcu_text(const nasdqn_test::GoldenRun& run) {
  std::string text = nasdqn_test::golden_text(run);
  for (int line = 0; line < 2 && !text.empty() && text[0] == '#'; ++line) {
    text.erase(0, text.find('\n') + 1);
  }
  return "# nasdqn MCU-profile golden run (lib/src/mcu_profile.cpp), also printed by the Cortex-M4F\n"
         "# firmware (platform/cortex-m). Regenerate only with tools/regen-golden and explain why.\n" +
         text;
}

// tests/golden/m4_act_cost.txt: one line per shape, then the combined hash.
bool print_act_cost() {
  static float params[act_cost::kMaxParams];
  static float scratch[act_cost::kMaxScratchFloats];
  static float observations[3 * act_cost::kRing];
  std::uint32_t hashes[act_cost::kShapeCount];
  std::printf(
      "# Q-value hashes of the act-cost workload (platform/cortex-m/act_cost.h: the 9 ReLU shapes of\n"
      "# `nasdqn bench --act`, weights from mlp_init, seed 1), which the Cortex-M4F image\n"
      "# fw_act_cost must print (m4_act_cost_firmware) and the host computes (the act_cost suite).\n"
      "# Instruction counts are not stored: they depend on the compiler. Regenerate only with\n"
      "# tools/regen-golden and explain why.\n");
  for (int s = 0; s < act_cost::kShapeCount; ++s) {
    const nasdqn::ArchConfig& arch = act_cost::kShapes[s];
    nasdqn::Policy policy;
    if (!act_cost::setup(arch, params, scratch, sizeof scratch, observations, &policy).ok()) return false;
    bool agrees = false;
    hashes[s] = act_cost::q_hash(policy, observations, &agrees);
    if (!agrees) return false;
    std::printf("act %ux%u weights %zu q %08x\n", static_cast<unsigned>(arch.layers),
                static_cast<unsigned>(arch.units), nasdqn::param_count(arch), static_cast<unsigned>(hashes[s]));
  }
  std::printf("golden %08x\n", static_cast<unsigned>(act_cost::combined_hash(hashes)));
  return true;
}
}  // namespace

// The hardware-in-the-loop example's run (platform/cortex-m/hil_loop.h).
bool print_hil() {
  std::vector<unsigned char> storage(hil::kStorageBytes + 64u);
  void* aligned = storage.data() + (64u - reinterpret_cast<std::uintptr_t>(storage.data()) % 64u) % 64u;
  std::vector<std::uint8_t> blob(6 * 1024);
  hil::RunResult run;
  if (hil::run_example(aligned, hil::kStorageBytes, blob.data(), blob.size(), &run) != NASDQN_OK) return false;
  std::printf("# nasdqn hardware-in-the-loop example (platform/cortex-m/hil_loop.h): the MCU profile's NAS-DQN\n"
              "# trained through nasdqn_trainer_act/tell on the firmware's simulated rig; fw_hil prints the same.\n"
              "# Regenerate only with tools/regen-golden --hil and explain why.\n");
  std::printf("host storage %zu bytes, switches %u\n", run.storage_bytes, run.switches);
  for (std::uint32_t e = 0; e < hil::kEpisodes; ++e) {
    std::uint32_t bits;
    std::memcpy(&bits, &run.returns[e], sizeof bits);
    std::printf("episode %u return %08x\n", e + 1u, bits);
  }
  std::printf("golden %016llx\n", static_cast<unsigned long long>(run.hash));
  return true;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--hil") == 0) {
    if (print_hil()) return 0;
    std::fprintf(stderr, "hardware-in-the-loop example failed to run\n");
    return 1;
  }
  if (argc > 1 && std::strcmp(argv[1], "--act-cost") == 0) {
    if (print_act_cost()) return 0;
    std::fprintf(stderr, "act-cost workload failed to run\n");
    return 1;
  }
  const bool mcu = argc > 1 && std::strcmp(argv[1], "--mcu") == 0;
  const bool cartpole = argc > 1 && std::strcmp(argv[1], "--cartpole") == 0;
  if (argc > 1 && !mcu && !cartpole) {
    std::fprintf(stderr, "usage: golden_print [--mcu | --cartpole | --act-cost | --hil]\n");
    return 2;
  }
  static nasdqn_test::GoldenRun run;
  const bool ran = mcu ? run_mcu(&run)
                       : nasdqn_test::run_golden(&run, cartpole ? nasdqn::PlantKind::kCartPole
                                                                : nasdqn::PlantKind::kPendulum);
  if (!ran) {
    std::fprintf(stderr, "golden scenario failed to run\n");
    return 1;
  }
  const std::string text =
      mcu ? mcu_text(run) : (cartpole ? nasdqn_test::cartpole_golden_text(run) : nasdqn_test::golden_text(run));
  std::fputs(text.c_str(), stdout);
  return 0;
}
