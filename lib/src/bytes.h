// Little-endian byte writer and bounds-checked reader over caller memory,
// for the serialized formats (checkpoints, policy blobs). The reader never
// reads past its end: a short read sets `failed` and yields zeros.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace nasdqn {

struct ByteWriter {
  std::uint8_t* out = nullptr;  // nullptr: only count
  std::size_t pos = 0;

  void u8(std::uint8_t v) {
    if (out != nullptr) out[pos] = v;
    pos += 1;
  }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void boolean(bool v) { u8(v ? 1u : 0u); }
  void bytes(const std::uint8_t* data, std::size_t n) {
    if (out != nullptr) std::memcpy(out + pos, data, n);
    pos += n;
  }
};

struct ByteReader {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  bool failed = false;

  bool can_read(std::size_t n) const { return !failed && n <= size - pos; }
  std::uint8_t u8() {
    if (!can_read(1)) {
      failed = true;
      return 0;
    }
    return data[pos++];
  }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    const std::uint16_t hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(u8()) << (8 * k);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(u8()) << (8 * k);
    return v;
  }
  float f32() {
    const std::uint32_t bits = u32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // Reads a strict boolean: any byte other than 0 or 1 fails the read.
  bool boolean() {
    const std::uint8_t b = u8();
    if (b > 1u) failed = true;
    return b == 1u;
  }
  bool skip(std::size_t n) {
    if (!can_read(n)) {
      failed = true;
      return false;
    }
    pos += n;
    return true;
  }
};

}  // namespace nasdqn
