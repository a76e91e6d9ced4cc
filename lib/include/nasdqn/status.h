// Status values: how every fallible nasdqn function reports an error.
//
// lib/ never throws, aborts or prints. A function that can fail returns a
// Status whose message is a static string naming the field and the rule that
// was broken, so a caller on a microcontroller can log it without formatting.
#pragma once

#include <cstdint>

namespace nasdqn {

enum class StatusCode : std::uint8_t {
  kOk = 0,
  kInvalidArgument,   // a value out of its documented range
  kNonFinite,         // NaN or Inf where a finite number is required
  kCapacityExceeded,  // a request larger than the capacity fixed at init
  kBufferTooSmall,    // caller-provided storage is smaller than required
  kCorruptData,       // a serialized blob failed validation
  kVersionMismatch,   // a serialized blob of another format version
  kFailedPrecondition, // the object is not in a state that allows the call
  kInvalidObservation  // a sensor reading outside what the plant can produce
};

struct [[nodiscard]] Status {
  StatusCode code = StatusCode::kOk;
  const char* message = "ok";

  constexpr bool ok() const { return code == StatusCode::kOk; }
};

constexpr Status ok_status() { return Status{StatusCode::kOk, "ok"}; }
constexpr Status make_error(StatusCode code, const char* message) {
  return Status{code, message};
}

// A stable lower-case name for the code ("invalid_argument", ...).
const char* status_code_name(StatusCode code);

}  // namespace nasdqn

// Returns early from the enclosing function when `expr` yields an error.
#define NASDQN_RETURN_IF_ERROR(expr)            \
  do {                                          \
    const ::nasdqn::Status nasdqn_status_ = (expr); \
    if (!nasdqn_status_.ok()) return nasdqn_status_; \
  } while (0)
