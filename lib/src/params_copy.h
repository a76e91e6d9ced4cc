// Copying a network's parameters (online to target, new online to new
// target): one definition for the trainer and the architecture update.
#pragma once

#include <cstddef>

namespace nasdqn {

inline void copy_params(const float* from, float* to, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) to[k] = from[k];
}

}  // namespace nasdqn
