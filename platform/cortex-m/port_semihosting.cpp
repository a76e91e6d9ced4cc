// port.h over Arm semihosting (a debugger, or qemu-system-arm with
// -semihosting-config enable=on,target=native): SYS_WRITE0 for text and
// SYS_EXIT for the end of the program. Without a debugger attached the
// BKPT instruction faults, so this port is for test images only.
#include "port.h"

#include <cstdint>

namespace {
constexpr std::uint32_t kSysWrite0 = 0x04;  // r1: NUL-terminated string
constexpr std::uint32_t kSysExit = 0x18;    // r1: reason code (AArch32 form)
// Reason codes of SYS_EXIT. On AArch32 the reason is the whole message:
// ApplicationExit means success (qemu exits 0), anything else failure
// (qemu exits 1).
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;
constexpr std::uint32_t kAdpStoppedRunTimeErrorUnknown = 0x20023;

std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
}  // namespace

extern "C" void port_write(const char* text) { semihost(kSysWrite0, text); }

extern "C" void port_exit(int code) {
  const std::uint32_t reason = code == 0 ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeErrorUnknown;
  for (;;) semihost(kSysExit, reinterpret_cast<const void*>(reason));
}
