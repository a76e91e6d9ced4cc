// Transcendentals over whole arrays, several values per instruction, with
// the bits of the scalar dmath functions (tests/test_dmath.cpp checks them
// against each other).
#pragma once

#include <cstddef>

namespace nasdqn {
namespace dmath {

// z[k] = dmath::tanh(z[k]) for k < count.
void tanh_array(float* z, std::size_t count);

}  // namespace dmath
}  // namespace nasdqn
