// Test image: the MCU profile's golden run (lib/src/mcu_profile.cpp) inside
// the 128 KiB RAM budget, storage in a static array. Prints one line per
// agent, `golden: <16 hex>` (tests/golden/mcu_golden.txt holds the host's
// value), the stack high-water mark and the Trainer size, then exits
// through semihosting.
#include <cstdint>

#include "nasdqn/mcu_profile.h"
#include "port.h"
#include "startup.h"
#include "text.h"

using fw::write_line;

namespace {
alignas(nasdqn::kStorageAlignment) unsigned char g_storage[nasdqn::kMcuStorageBytes];
nasdqn::GoldenAgentResult g_results[nasdqn::kMcuGoldenAgentCount];
}  // namespace

int main() {
  std::uint64_t hash = 0;
  const nasdqn::Status s = nasdqn::mcu_golden_hash(g_storage, sizeof g_storage, g_results, &hash);
  if (!s.ok()) {
    write_line("mcu golden run failed: ", s.message, "");
    return 1;
  }
  char hex[17];
  for (std::uint32_t a = 0; a < nasdqn::kMcuGoldenAgentCount; ++a) {
    fw::hex64(g_results[a].hash, hex);
    write_line("agent ", nasdqn::golden_agent_name(a), "");
    write_line("  hash ", hex, "");
  }
  fw::hex64(hash, hex);
  write_line("golden: ", hex, "");
  char dec[11];
  fw::dec32(startup_stack_high_water(), dec);
  write_line("stack high water: ", dec, " bytes");
  fw::dec32(static_cast<std::uint32_t>(sizeof(nasdqn::Trainer)), dec);
  write_line("sizeof(Trainer): ", dec, " bytes");
  return 0;
}
