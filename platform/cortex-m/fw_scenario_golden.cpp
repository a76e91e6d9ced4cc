// Test image: the full golden scenario (lib/src/golden.cpp), the one every
// host and cross build checks against tests/golden/golden_scenario.txt. Its
// largest network (4x128) needs about 1 MiB of storage, so this image puts
// the block in the board's PSRAM; it proves the Cortex-M4F computes the
// scenario's bits, not that the scenario fits a microcontroller.
#include <cstdint>

#include "nasdqn/golden.h"
#include "port.h"
#include "text.h"

namespace {
constexpr std::size_t kStorageBytes = 2u << 20;
__attribute__((section(".psram"))) alignas(nasdqn::kStorageAlignment) unsigned char g_storage[kStorageBytes];
nasdqn::GoldenAgentResult g_results[nasdqn::kGoldenAgentCount];
}  // namespace

int main() {
  const std::size_t bytes = nasdqn::golden_storage_bytes();
  if (bytes > kStorageBytes) {
    port_write("golden scenario needs more than the 2 MiB PSRAM block\n");
    return 1;
  }
  char hex[17];
  for (std::uint32_t a = 0; a < nasdqn::kGoldenAgentCount; ++a) {
    const nasdqn::Status s = nasdqn::golden_run_agent(a, g_storage, bytes, &g_results[a]);
    if (!s.ok()) {
      port_write("golden scenario failed: ");
      port_write(s.message);
      port_write("\n");
      return 1;
    }
    fw::hex64(g_results[a].hash, hex);
    port_write("agent ");
    port_write(nasdqn::golden_agent_name(a));
    port_write(" hash ");
    port_write(hex);
    port_write("\n");
  }
  fw::hex64(nasdqn::golden_combined_hash(g_results, nasdqn::kGoldenAgentCount), hex);
  port_write("golden: ");
  port_write(hex);
  port_write("\n");
  return 0;
}
