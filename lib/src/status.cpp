#include "nasdqn/status.h"

namespace nasdqn {

const char* status_code_name(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidArgument: return "invalid_argument";
    case StatusCode::kNonFinite: return "non_finite";
    case StatusCode::kCapacityExceeded: return "capacity_exceeded";
    case StatusCode::kBufferTooSmall: return "buffer_too_small";
    case StatusCode::kCorruptData: return "corrupt_data";
    case StatusCode::kVersionMismatch: return "version_mismatch";
    case StatusCode::kFailedPrecondition: return "failed_precondition";
    case StatusCode::kInvalidObservation: return "invalid_observation";
  }
  return "unknown";  // GCOVR_EXCL_LINE: the switch above covers every value
}

}  // namespace nasdqn
