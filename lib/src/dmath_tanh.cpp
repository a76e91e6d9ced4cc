// tanh, one value at a time: the special cases, the saturation and the
// choice between the series and the compensated quotient over expm1. The
// two formulas are dmath_core.h's, shared with the lane-parallel tanh of
// the kernels (dmath_lanes.cpp), which takes the same branches lane by lane
// and so must agree with this file bit for bit (tests/test_dmath.cpp).
// Rules: dmath_scalar.h.

#include "nasdqn/dmath.h"

#include <cstdint>

#include "dmath_core.h"
#include "dmath_scalar.h"

namespace nasdqn {
namespace dmath {
namespace {

using scalar::from_bits;
using scalar::is_nan_bits;
using scalar::kAbsMask;
using scalar::kSignMask;
using scalar::quiet_nan;
using scalar::to_bits;

}  // namespace

float tanh(float x) {
  const std::uint32_t ix = to_bits(x);
  if (is_nan_bits(ix)) return quiet_nan();
  const std::uint32_t sign = ix & kSignMask;
  const std::uint32_t ax_bits = ix & kAbsMask;
  // |x| > 9 (also +-Inf): saturate to exactly +-1. (tanh(9) = 1 - 3.05e-8,
  // so for 9 < |x| < 9.02 this is one ulp from the rounded true value.)
  if (ax_bits > 0x41100000u) return sign != 0u ? -1.0f : 1.0f;
  // |x| < 2^-12: tanh x = x (1 - x^2/3 + ...) rounds to x; keeps -0.
  if (ax_bits < 0x39800000u) return x;
  const float ax = from_bits(ax_bits);
  // Computed on |x| and the sign copied back, so tanh(-x) == -tanh(x) bit
  // for bit.
  // The series below atanh(1/2), the compensated quotient above (see
  // dmath_core.h for both and their error budgets).
  const float t = ax_bits < core::kTanhSeriesBelowBits ? core::tanh_series(ax)
                                                       : core::tanh_from_expm1(expm1(2.0f * ax));
  return from_bits(to_bits(t) | sign);
}

}  // namespace dmath
}  // namespace nasdqn
