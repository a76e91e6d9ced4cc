// Library bounds on a plant's sizes. They size the fixed records (a step's
// observation, a plant's state, a policy's box); the memory a trainer takes
// follows from its plant's actual sizes.
#pragma once

#include <cstdint>

namespace nasdqn {

constexpr std::uint32_t kMaxObservationSize = 8;
constexpr std::uint32_t kMaxActionCount = 8;
constexpr std::uint32_t kMaxPlantStateSize = 4;  // the classic-control plants need at most 4

}  // namespace nasdqn
