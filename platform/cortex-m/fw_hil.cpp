// Hardware in the loop: the firmware owns the plant (the rig, hil_rig.h,
// simulated here in its own module as the stand-in for a real one) and
// trains the MCU profile's NAS-DQN on it through the C API, one
// nasdqn_trainer_act and one nasdqn_trainer_tell per period
// (hil_loop.cpp). Prints each episode's return bits, the storage it used,
// the stack high-water mark and `golden: <16 hex>`, which must equal the
// host's run of the same loop (tests/golden/hil_golden.txt).
#include <cstdint>

#include "hil_loop.h"
#include "port.h"
#include "startup.h"
#include "text.h"

using fw::write_line;

namespace {
alignas(64) unsigned char g_storage[hil::kStorageBytes];
std::uint8_t g_blob[6 * 1024];
hil::RunResult g_result;
}  // namespace

int main() {
  const int s = hil::run_example(g_storage, sizeof g_storage, g_blob, sizeof g_blob, &g_result);
  if (s != NASDQN_OK) {
    write_line("hil run failed: ", nasdqn_status_message(s), "");
    return 1;
  }
  char hex[17];
  char dec[11];
  for (std::uint32_t e = 0; e < hil::kEpisodes; ++e) {
    std::uint32_t bits;
    __builtin_memcpy(&bits, &g_result.returns[e], sizeof bits);
    fw::hex32(bits, hex);
    fw::dec32(e + 1u, dec);
    port_write("episode ");
    write_line(dec, " return ", hex);
  }
  fw::dec32(g_result.switches, dec);
  write_line("switches: ", dec, "");
  fw::dec32(static_cast<std::uint32_t>(g_result.storage_bytes), dec);
  write_line("storage: ", dec, " bytes");
  fw::dec32(startup_stack_high_water(), dec);
  write_line("stack high water: ", dec, " bytes");
  fw::hex64(g_result.hash, hex);
  write_line("golden: ", hex, "");
  return 0;
}
