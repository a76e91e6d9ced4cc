#include "nasdqn/search_space.h"

namespace nasdqn {

Status search_space_validate(const SearchSpace& space) {
  if (space.size == 0u) {
    return make_error(StatusCode::kInvalidArgument, "search space is empty");
  }
  if (space.size > kMaxSearchSpace) {
    return make_error(StatusCode::kCapacityExceeded, "search space holds more than 64 configurations");
  }
  for (std::uint16_t k = 0; k < space.size; ++k) {
    NASDQN_RETURN_IF_ERROR(arch_validate(space.configs[k]));
    for (std::uint16_t j = 0; j < k; ++j) {
      if (same_shape(space.configs[j], space.configs[k])) {
        return make_error(StatusCode::kInvalidArgument, "search space lists a configuration twice");
      }
    }
  }
  return ok_status();
}

int search_space_find(const SearchSpace& space, const ArchConfig& c) {
  for (std::uint16_t k = 0; k < space.size && k < kMaxSearchSpace; ++k) {
    if (same_shape(space.configs[k], c)) return k;
  }
  return -1;
}

}  // namespace nasdqn
