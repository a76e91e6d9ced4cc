// exp, expm1 and log: the exponential reduced by ln2 into 2^k times a
// polynomial on |r| <= ln2/2, and the logarithm split into its binary
// exponent and the atanh series of the mantissa. One file because both
// sides rest on the same two-float ln2 (dmath_core.h) and the same exact
// powers of two. tanh (dmath_tanh.cpp) is built on expm1. Rules:
// dmath_scalar.h.

#include "nasdqn/dmath.h"

#include <cstdint>

#include "dmath_core.h"
#include "dmath_scalar.h"

namespace nasdqn {
namespace dmath {
namespace {

using core::expm1_poly;
using core::kLn2Hi;
using core::kLn2Lo;
using scalar::from_bits;
using scalar::is_nan_bits;
using scalar::kAbsMask;
using scalar::kInfBits;
using scalar::kSignMask;
using scalar::neg_inf;
using scalar::pos_inf;
using scalar::pow2i;
using scalar::quiet_nan;
using scalar::to_bits;

// ---------------------------------------------------------------------------
// exp / expm1 core.

// Range reduction shared by exp and expm1: x = k*ln2 + (r + rc), |r| <~ ln2/2,
// rc the rounding error of r. Requires |x| <= 104 so |k| <= 151.
inline void exp_reduce(float x, int& k, float& r, float& rc) {
  float kf;
  core::exp_reduce(x, kf, r, rc);
  k = static_cast<int>(kf);  // exact: kf is an integer in [-151, 129]
}

// y * 2^k for k in [-150, 128], y in [0.5, 2]. Two exact-range steps so
// neither power of two leaves the normal range: y * 2^k1 stays normal, and
// only the second multiplication rounds (once) into the subnormal range or
// overflows to +Inf.
inline float scale_pow2(float y, int k) {
  const int k1 = k / 2;  // truncates toward zero; |k1|, |k - k1| <= 75
  return (y * pow2i(k1)) * pow2i(k - k1);
}

}  // namespace

// ---------------------------------------------------------------------------

float exp(float x) {
  const std::uint32_t ix = to_bits(x);
  if (is_nan_bits(ix)) return quiet_nan();
  // Beyond these the result is certainly +Inf / +0 (ln(FLT_MAX) = 88.72,
  // ln(2^-150) = -103.97); also catches +-Inf. Between 88.72 and 89 the
  // final scaling overflows to +Inf by itself, and between -104 and -103.97
  // it rounds to 0 by itself.
  if (x > 89.0f) return pos_inf();
  if (x < -104.0f) return 0.0f;
  int k;
  float r, rc;
  exp_reduce(x, k, r, rc);
  // e^x = 2^k * (1 + (e^(r+rc) - 1)); 1 + q is the only large rounding.
  // Results below 2^-126 are subnormal, rounded once from 1 + q (so within
  // about one subnormal ulp).
  const float y = 1.0f + expm1_poly(r, rc);
  return scale_pow2(y, k);
}

float expm1(float x) {
  const std::uint32_t ix = to_bits(x);
  if (is_nan_bits(ix)) return quiet_nan();
  if (x > 89.0f) return pos_inf();
  // e^x < 2^-25 below -17.33, so e^x - 1 rounds to -1 (also catches -Inf).
  if (x < -18.0f) return -1.0f;
  const std::uint32_t ax = ix & kAbsMask;
  // |x| < 2^-25: e^x - 1 = x (1 + x/2 + ...) rounds to x; returns -0 for -0.
  if (ax < 0x33000000u) return x;
  // |x| < 0.5: the polynomial directly, no reduction. Reducing here would
  // mean computing 2^k(1+q) - 1 with k = +-1 and q near -0.29, which cancels.
  if (ax < 0x3F000000u) return expm1_poly(x, 0.0f);
  int k;
  float r, rc;
  exp_reduce(x, k, r, rc);  // |x| >= 0.5, so k != 0
  const float q = expm1_poly(r, rc);
  if (k > 24) {
    // e^x - 1 = 2^k * (1 + (q - 2^-k)): 1 - 2^-k is no longer exact, but
    // q - 2^-k is (nearly) exact and the single rounding of 1 + (q - 2^-k)
    // is the only one before the exact (or overflowing) scaling. For k >= 64
    // the 2^-k is far below the rounding error of q and is dropped (2^-k
    // would also leave the normal range for k > 126).
    const float qk = k < 64 ? q - pow2i(-k) : q;
    return scale_pow2(1.0f + qk, k);
  }
  if (k < -24) {
    // x in [-18, -16.98): the result is -1 + 2^k(1+q), 2^k(1+q) < 2^-24.
    return (1.0f + q) * pow2i(k) - 1.0f;
  }
  // e^x - 1 = 2^k * (q + (1 - 2^-k)). For |k| <= 24, 1 - 2^-k is exact
  // (at most 24 significant bits) and the multiplication by 2^k is exact,
  // so the one addition is the only rounding.
  return (q + (1.0f - pow2i(-k))) * pow2i(k);
}

// log constants: 2/(2n+1) rounded, for log(m) = 2*atanh(s) = 2s + 2s^3/3 + ...
constexpr float kLog3 = 0.666666687f;  // 2/3
constexpr float kLog5 = 0.400000006f;  // 2/5
constexpr float kLog7 = 0.285714298f;  // 2/7
constexpr float kLog9 = 0.222222224f;  // 2/9
constexpr float kLog11 = 0.181818187f; // 2/11
constexpr float kLog13 = 0.15384616f;  // 2/13

float log(float x) {
  std::uint32_t ix = to_bits(x);
  if (is_nan_bits(ix)) return quiet_nan();
  if ((ix & kAbsMask) == 0u) return neg_inf();  // log(+-0) = -Inf
  if ((ix & kSignMask) != 0u) return quiet_nan();  // x < 0, including -Inf
  if (ix == kInfBits) return pos_inf();
  int e = 0;
  if (ix < 0x00800000u) {
    // Subnormal: scale by 2^25 (exact) so the exponent field is meaningful.
    ix = to_bits(x * 33554432.0f);
    e = -25;
  }
  e += static_cast<int>(ix >> 23) - 127;
  std::uint32_t mbits = ix & 0x007FFFFFu;
  // m in [sqrt(2)/2, sqrt(2)): mantissas at or above 0x3504F4 (1.41421366,
  // the first float above sqrt(2)) are halved, so |m - 1| <= 0.415 and the
  // series variable s below satisfies |s| <= 0.1716.
  if (mbits >= 0x003504F4u) {
    mbits |= 0x3F000000u;  // m/2 in [0.7071, 1)
    e += 1;
  } else {
    mbits |= 0x3F800000u;  // m in [1, 1.4142)
  }
  const float m = from_bits(mbits);
  // With f = m - 1 (exact, Sterbenz) and s = f/(2+f) = (m-1)/(m+1):
  //   log m = 2 atanh s = 2s + s*T,  T = s^2 (2/3 + s^2 (2/5 + ...)),
  // and since s(2+f) = f, 2s = f - s*f, so
  //   log m = f - s*(f - T).
  // The exact f carries the leading part; s (rounded twice) only enters the
  // correction s*(f - T) ~ f^2/2, so its error is scaled down by |f|/2.
  // Truncation after s^13 (next term 2 s^15/15 < 4e-13).
  const float f = m - 1.0f;
  const float s = f / (2.0f + f);
  const float z = s * s;
  const float t =
      z * (kLog3 + z * (kLog5 + z * (kLog7 + z * (kLog9 + z * (kLog11 + z * kLog13)))));
  const float ef = static_cast<float>(e);   // |e| <= 150: exact
  const float hi = ef * kLn2Hi;             // exact (trailing zeros of kLn2Hi)
  const float lo = ef * kLn2Lo - s * (f - t);
  return hi + (f + lo);
}

}  // namespace dmath
}  // namespace nasdqn
