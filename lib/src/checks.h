// Small validation helpers shared by the init functions of lib/.
#pragma once

#include <cstdint>
#include <cstring>

#include "nasdqn/status.h"

namespace nasdqn {

// Finite test from the bit pattern: independent of compiler flags that could
// let std::isfinite be folded away.
inline bool is_finite(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7F800000u) != 0x7F800000u;
}

inline Status check_finite(float x, const char* message) {
  return is_finite(x) ? ok_status() : make_error(StatusCode::kNonFinite, message);
}

inline Status check_positive(float x, const char* message) {
  if (!is_finite(x)) return make_error(StatusCode::kNonFinite, message);
  return x > 0.0f ? ok_status() : make_error(StatusCode::kInvalidArgument, message);
}

inline Status check_non_negative(float x, const char* message) {
  if (!is_finite(x)) return make_error(StatusCode::kNonFinite, message);
  return x >= 0.0f ? ok_status() : make_error(StatusCode::kInvalidArgument, message);
}

// lo <= x <= hi, finite.
inline Status check_in_range(float x, float lo, float hi, const char* message) {
  if (!is_finite(x)) return make_error(StatusCode::kNonFinite, message);
  return (x >= lo && x <= hi) ? ok_status() : make_error(StatusCode::kInvalidArgument, message);
}

}  // namespace nasdqn
