// Prints the golden scenario's results in the format of
// tests/golden/golden_scenario.txt (used by tools/regen-golden).
//   golden_print         the scenario (lib/src/golden.cpp)
//   golden_print --mcu   the microcontroller profile's golden run
//                        (lib/src/mcu_profile.cpp), tests/golden/mcu_golden.txt
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "nasdqn/mcu_profile.h"
#include "support/golden_text.h"

namespace {
bool run_mcu(nasdqn_test::GoldenRun* out) {
  const std::size_t bytes = nasdqn::mcu_golden_storage_bytes();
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
}  // namespace

int main(int argc, char** argv) {
  const bool mcu = argc > 1 && std::strcmp(argv[1], "--mcu") == 0;
  if (argc > 1 && !mcu) {
    std::fprintf(stderr, "usage: golden_print [--mcu]\n");
    return 2;
  }
  static nasdqn_test::GoldenRun run;
  if (!(mcu ? run_mcu(&run) : nasdqn_test::run_golden(&run))) {
    std::fprintf(stderr, "golden scenario failed to run\n");
    return 1;
  }
  std::fputs((mcu ? mcu_text(run) : nasdqn_test::golden_text(run)).c_str(), stdout);
  return 0;
}
