// port.h over UART0 of the MPS2 AN386 (an Arm CMSDK APB UART at
// 0x40004000): the product-style seam, no debugger needed. On qemu the
// UART is `-serial stdio`. There is nowhere to exit to, so port_exit()
// sleeps forever.
#include "port.h"

#include <cstdint>

namespace {
struct CmsdkUart {
  volatile std::uint32_t data;     // 0x00 write: transmit
  volatile std::uint32_t state;    // 0x04 bit 0: TX buffer full
  volatile std::uint32_t ctrl;     // 0x08 bit 0: TX enable
  volatile std::uint32_t intstatus;
  volatile std::uint32_t bauddiv;  // 0x10 >= 16
};
CmsdkUart& uart0() { return *reinterpret_cast<CmsdkUart*>(0x40004000u); }
bool g_ready = false;

void uart_init() {
  uart0().bauddiv = 16u;  // 25 MHz / 16; qemu ignores the rate
  uart0().ctrl = 1u;
  g_ready = true;
}
}  // namespace

extern "C" void port_write(const char* text) {
  if (!g_ready) uart_init();
  for (; *text != '\0'; ++text) {
    while ((uart0().state & 1u) != 0u) {
    }
    uart0().data = static_cast<std::uint8_t>(*text);
  }
}

extern "C" void port_exit(int code) {
  port_write(code == 0 ? "exit 0\n" : "exit failure\n");
  for (;;) asm volatile("wfi");
}
