// Text without printf: fixed-width hex and decimal into caller buffers, so
// a firmware carries no formatting library.
#pragma once

#include <cstdint>

#include "port.h"

namespace fw {

// a, b and c, then an end of line, through port_write.
inline void write_line(const char* a, const char* b, const char* c) {
  port_write(a);
  port_write(b);
  port_write(c);
  port_write("\n");
}

// 16 lower-case hex digits and a NUL (out holds 17 chars).
inline void hex64(std::uint64_t v, char* out) {
  for (int k = 15; k >= 0; --k) {
    out[k] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  out[16] = '\0';
}

// 8 lower-case hex digits and a NUL (out holds 9 chars).
inline void hex32(std::uint32_t v, char* out) {
  for (int k = 7; k >= 0; --k) {
    out[k] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  out[8] = '\0';
}

// Decimal without leading zeros and a NUL (out holds 11 chars).
inline void dec32(std::uint32_t v, char* out) {
  char tmp[10];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  for (int k = 0; k < n; ++k) out[k] = tmp[n - 1 - k];
  out[n] = '\0';
}

}  // namespace fw
