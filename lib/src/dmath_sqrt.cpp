// sqrt: the one dmath function the hardware computes (IEEE-754 requires it
// correctly rounded, so every conforming FPU gives the same bits); only
// the NaN cases are taken out of the FPU's hands. Rules: dmath_scalar.h.

#include "nasdqn/dmath.h"

#include <cmath>  // std::sqrt(float) only
#include <cstdint>

#include "dmath_scalar.h"

namespace nasdqn {
namespace dmath {
namespace {

using scalar::is_nan_bits;
using scalar::quiet_nan;
using scalar::to_bits;

}  // namespace

float sqrt(float x) {
  const std::uint32_t ix = to_bits(x);
  // NaN in and x < 0 give the canonical NaN, not whatever the FPU makes.
  // -0 is not < 0: sqrt(-0) = -0 as IEEE requires.
  if (is_nan_bits(ix) || x < 0.0f) return quiet_nan();
  return std::sqrt(x);  // IEEE-754 requires sqrt to be correctly rounded
}

}  // namespace dmath
}  // namespace nasdqn
