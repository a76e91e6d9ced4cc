// Copying a network's parameters (online to target, new online to new
// target), and scanning them for NaN/Inf: one definition for the trainer,
// the architecture update and the race.
#pragma once

#include <cstddef>

#include "checks.h"

namespace nasdqn {

inline void copy_params(const float* from, float* to, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) to[k] = from[k];
}

// Every parameter finite (the divergence scan): one bit test each, and no
// early exit, so that it costs the same on every call.
inline bool params_finite(const float* params, std::size_t count) {
  bool finite = true;
  for (std::size_t k = 0; k < count; ++k) finite = finite && is_finite(params[k]);
  return finite;
}

}  // namespace nasdqn
