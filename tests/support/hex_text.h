// Fixed-width lowercase hex of 32-bit values, as the golden files and the
// firmware print them (8 digits, no prefix).
#pragma once

#include <cstdint>
#include <string>

namespace nasdqn_test {

inline std::string hex8(std::uint32_t v) {
  char buf[9];
  for (int k = 7; k >= 0; --k) {
    buf[k] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  buf[8] = '\0';
  return buf;
}

}  // namespace nasdqn_test
