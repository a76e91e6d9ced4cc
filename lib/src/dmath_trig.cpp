// sin and cos: the argument reduced by pi/2 (Cody-Waite up to 2^17,
// Payne-Hanek beyond, both exact enough that the reduced argument is good
// to a few ulp even next to a multiple of pi/2) and the two polynomials on
// the reduced argument. One file because the two functions are the same
// reduction and polynomials taken in a different quadrant order; the
// pendulum calls both every step. Rules: dmath_scalar.h.

#include "nasdqn/dmath.h"

#include <cstdint>

#include "dmath_core.h"
#include "dmath_scalar.h"

namespace nasdqn {
namespace dmath {
namespace {

using core::round_small;
using core::two_prod_err;
using core::two_sum;
using scalar::kAbsMask;
using scalar::kInfBits;
using scalar::kSignMask;
using scalar::pow2i;
using scalar::quiet_nan;
using scalar::to_bits;

// ---------------------------------------------------------------------------
// sin / cos core.

// Taylor coefficients for sin (odd powers) and cos (even powers), rounded.
constexpr float kSin3 = -0.166666672f;     // -1/3!
constexpr float kSin5 = 0.00833333377f;    //  1/5!
constexpr float kSin7 = -0.000198412701f;  // -1/7!
constexpr float kSin9 = 2.75573188e-06f;   //  1/9!
constexpr float kSin11 = -2.50521079e-08f; // -1/11!
constexpr float kCos4 = 0.0416666679f;     //  1/4!
constexpr float kCos6 = -0.00138888892f;   // -1/6!
constexpr float kCos8 = 2.48015876e-05f;   //  1/8!
constexpr float kCos10 = -2.755732e-07f;   // -1/10!
constexpr float kCos12 = 2.08767559e-09f;  //  1/12!

// sin(r + rl), |r| <= 0.81, |rl| <= ulp(r)/2. Truncation after r^11: the
// next term r^13/13! is < 1.3e-11 relative. sin(r + rl) ~= sin(r) + rl *
// (1 - r^2/2); the rl*r^2/2 part is below 0.2 ulp and kept anyway since it
// costs two operations.
inline float sin_poly(float r, float rl) {
  const float z = r * r;
  const float p = kSin3 + z * (kSin5 + z * (kSin7 + z * (kSin9 + z * kSin11)));
  const float rl_term = rl - rl * (0.5f * z);
  return r + (rl_term + (r * z) * p);
}

// cos(r + rl), |r| <= 0.81. cos = 1 - z/2 + z^2 * (1/4! - z/6! + ...),
// truncated after z^6 (next term r^14/14! < 1e-12). 1 - z/2 is done as an
// exact two-term sum (w + werr) so its rounding does not add to the error,
// and z itself is carried as z + zl (Dekker) because z/2 is the largest
// correction (up to 0.31) and a plain fl(r*r) would cost up to ~0.16 ulp.
// The rl part: cos(r + rl) ~= cos(r) - rl*r.
inline float cos_poly(float r, float rl) {
  const float z = r * r;
  const float zl = two_prod_err(r, r, z);
  const float hz = 0.5f * z;
  const float w = 1.0f - hz;            // hz <= 0.33, so w in [0.67, 1]
  const float werr = (1.0f - w) - hz;   // exact rounding error of 1 - hz
  const float p = kCos4 + z * (kCos6 + z * (kCos8 + z * (kCos10 + z * kCos12)));
  const float small = (z * z) * p - (0.5f * zl + r * rl);
  return w + (werr + small);
}

// pi/2 as the sum of three floats: kPio2A = fl(pi/2), kPio2B = fl(pi/2 - A),
// kPio2C = fl(pi/2 - A - B); |pi/2 - (A + B + C)| < 1.1e-23 (~2^-76).
//
// Why not the classic Cody-Waite split with trailing zeros in the leading
// parts: for |x| <= 1e5 (k < 2^17) each exact part could hold only 7 bits,
// so three parts carry pi/2 to ~2^-40. But some floats lie within 2^-27.8
// of a multiple of pi/2 (x = 252.898208618, k = 161), and to get r there to
// a few ulp we need pi/2 to ~2^-60 and beyond. Instead k*A and k*B are made
// exact with Dekker's two-product (pure float, no FMA), which lets every
// part use all 24 bits: 72+ bits of pi/2 from three floats.
constexpr float kPio2A = 1.57079637f;        // 0x3FC90FDB
constexpr float kPio2B = -4.37113883e-08f;   // 0xB33BBD2E
constexpr float kPio2C = -1.71512451e-15f;   // 0xA6F72CED
constexpr float kTwoOverPi = 0.636619747f;   // 0x3F22F983
constexpr std::uint32_t kPio4Bits = 0x3F490FDBu;       // fl(pi/4), slightly > pi/4
constexpr std::uint32_t kCodyWaiteMaxBits = 0x48000000u; // 131072 = 2^17

struct Reduced {
  float hi;         // x - q*pi/2 ~= hi + lo, |hi| <= ~0.8
  float lo;
  std::uint32_t q;  // quadrant, q mod 4 is what matters
};

// Cody-Waite reduction for pi/4 < |x| <= 2^17.
//   k = round(x * 2/pi), |k| <= 83443 < 2^17, computed with an error of at
//   most |x * 2/pi| * 2^-23 < 0.01, so |r| stays below pi/4 + 0.016.
//   r = x - k*A - k*B - k*C evaluated as follows:
//   * p1 + e1 == k*A exactly (two-product).
//   * x - p1 is exact: k >= 1 and x is within a factor of 2 of p1 (Sterbenz).
//   * (x - p1) - e1 is exact: both are multiples of 2^-24 (|x| > 0.78 so
//     ulp(x) >= 2^-24; k*A is a multiple of ulp(A) = 2^-23) and the result
//     |x - k*A| < 0.8 + k*|B| < 1 fits in 24 bits at that spacing.
//   * t - p2 is done as a TwoSum (exact), then the tiny remaining terms
//     (e2 and k*C, both < 2^-32) are added to its low part. If t and p2
//     nearly cancel, the TwoSum low part is 0 (Sterbenz) and only those
//     tiny terms carry error (~2^-55 absolute, plus k * 2^-76 from the
//     constant), so r is good to ~2^-27 relative even at |r| = 2^-27.8.
Reduced reduce_cody_waite(float x) {
  const float kf = round_small(x * kTwoOverPi);
  const float p1 = kf * kPio2A;
  const float e1 = two_prod_err(kf, kPio2A, p1);
  const float p2 = kf * kPio2B;
  const float e2 = two_prod_err(kf, kPio2B, p2);
  const float t = (x - p1) - e1;
  float h, l;
  two_sum(t, -p2, h, l);
  const float tail = l - (e2 + kf * kPio2C);
  Reduced out;
  two_sum(h, tail, out.hi, out.lo);
  // kf is an integer with |kf| < 2^17, so the conversion is exact; going
  // through int32 then uint32 gives k mod 2^32 (well defined for negative k).
  out.q = static_cast<std::uint32_t>(static_cast<std::int32_t>(kf));
  return out;
}

// 2/pi in binary, 32 bits per word, most significant first; word 0 is the
// integer part (zero) so that bit j after the binary point sits at bit
// position j + 31 of this big-endian bit string.
constexpr std::uint32_t kTwoOverPiBits[8] = {
    0x00000000u, 0xA2F9836Eu, 0x4E441529u, 0xFC2757D1u,
    0xF534DDC0u, 0xDB629599u, 0x3C439041u, 0xFE5163ABu,
};
// pi/2 * 2^62, rounded to nearest.
constexpr std::uint64_t kPio2Fixed62 = 0x6487ED5110B4611Aull;

// 32 bits of kTwoOverPiBits starting at bit position pos (pos <= 223).
inline std::uint32_t two_over_pi_window(unsigned pos) {
  const unsigned w = pos / 32u;
  const unsigned sh = pos % 32u;
  const std::uint64_t pair =
      (static_cast<std::uint64_t>(kTwoOverPiBits[w]) << 32) | kTwoOverPiBits[w + 1];
  return static_cast<std::uint32_t>((pair << sh) >> 32);
}

// High 64 bits of the 128-bit product a*b (exact floor), from 32-bit
// halves so it needs no __int128 (absent on 32-bit ARM).
inline std::uint64_t mul_hi64(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32;
  const std::uint64_t b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  return p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

// Payne-Hanek reduction for |x| > 2^17, all in integer arithmetic (exact
// and identical on every target). Outside the documented accuracy domain,
// but it keeps sin/cos accurate for every finite float instead of merely
// finite.
//   |x| = m * 2^E, m a 24-bit integer, E >= -6. x*2/pi = sum_j b_j m 2^(E-j);
//   bits with j <= E-2 contribute multiples of 4 and are skipped, so a 96-bit
//   window F of 2/pi starting at bit j0 = E-1 gives
//   (x*2/pi) mod 4 = (m*F mod 2^96) * 2^-94 + (error < 2^-70).
//   The top 2 bits are the quadrant, the next 64 the fraction f; rounding to
//   the nearest quadrant makes f signed in [-1/2, 1/2), and r = f * pi/2.
//   The float closest to a multiple of pi/2 above 2^17 has |r| = 2^-29.2
//   (x = 7.72918e28, found by exhaustive scan), and even there f keeps
//   34 significant bits.
Reduced reduce_payne_hanek(float x) {
  const std::uint32_t ix = to_bits(x);
  const std::uint32_t m = (ix & 0x007FFFFFu) | 0x00800000u;
  const int e = static_cast<int>((ix >> 23) & 0xFFu) - 150;  // in [-6, 104]
  const unsigned pos = static_cast<unsigned>(e + 30);        // (E - 1) + 31
  const std::uint64_t f0 = two_over_pi_window(pos);
  const std::uint64_t f1 = two_over_pi_window(pos + 32u);
  const std::uint64_t f2 = two_over_pi_window(pos + 64u);
  // (m * F) mod 2^96 as three 32-bit words L2:L1:L0.
  const std::uint64_t t2 = m * f2;
  const std::uint64_t t1 = m * f1 + (t2 >> 32);
  const std::uint64_t t0 = m * f0 + (t1 >> 32);
  const std::uint32_t l2 = static_cast<std::uint32_t>(t0);
  const std::uint32_t l1 = static_cast<std::uint32_t>(t1);
  const std::uint32_t l0 = static_cast<std::uint32_t>(t2);
  std::uint32_t q = l2 >> 30;
  std::uint64_t frac = (static_cast<std::uint64_t>(l2) << 34) |
                       (static_cast<std::uint64_t>(l1) << 2) | (l0 >> 30);
  bool negative = false;
  if ((frac >> 63) != 0u) {  // fraction >= 1/2: next quadrant, f = frac - 1
    q += 1u;
    frac = ~frac + 1u;  // 2^64 - frac, magnitude of the negative fraction
    negative = true;
  }
  // |r| = frac * 2^-64 * pi/2 ~= v * 2^-62.
  std::uint64_t v = mul_hi64(frac, kPio2Fixed62);
  Reduced out;
  if (v == 0u) {
    out.hi = 0.0f;
    out.lo = 0.0f;
  } else {
    int n = 0;  // normalize so bit 63 is set
    if ((v >> 32) == 0u) { v <<= 32; n += 32; }
    if ((v >> 48) == 0u) { v <<= 16; n += 16; }
    if ((v >> 56) == 0u) { v <<= 8; n += 8; }
    if ((v >> 60) == 0u) { v <<= 4; n += 4; }
    if ((v >> 62) == 0u) { v <<= 2; n += 2; }
    if ((v >> 63) == 0u) { v <<= 1; n += 1; }
    // Top 24 bits and the next 24 bits, each exactly representable; their
    // scales 2^(-22-n) and 2^(-46-n) stay within the normal range (n <= 63).
    const float hi = static_cast<float>(static_cast<std::uint32_t>(v >> 40)) * pow2i(-22 - n);
    const float lo = static_cast<float>(static_cast<std::uint32_t>((v >> 16) & 0xFFFFFFu)) *
                     pow2i(-46 - n);
    two_sum(hi, lo, out.hi, out.lo);  // round hi to nearest, keep the rest
  }
  if (negative) {
    out.hi = -out.hi;
    out.lo = -out.lo;
  }
  out.q = q;
  if ((ix & kSignMask) != 0u) {  // reduce(-x) = -reduce(x)
    out.hi = -out.hi;
    out.lo = -out.lo;
    out.q = 0u - out.q;
  }
  return out;
}

// Caller guarantees x is finite with |x| > fl(pi/4).
inline Reduced reduce_pio2(float x) {
  if ((to_bits(x) & kAbsMask) <= kCodyWaiteMaxBits) return reduce_cody_waite(x);
  return reduce_payne_hanek(x);
}

}  // namespace

// ---------------------------------------------------------------------------

float sin(float x) {
  const std::uint32_t ax = to_bits(x) & kAbsMask;
  if (ax >= kInfBits) return quiet_nan();  // sin(+-Inf) and sin(NaN)
  // |x| < 2^-12: sin x = x (1 - x^2/6) rounds to x (x^2/6 < 2^-26.5, below
  // half an ulp even at a power of two). This also returns -0 for -0.
  if (ax < 0x39800000u) return x;
  if (ax <= kPio4Bits) return sin_poly(x, 0.0f);
  const Reduced red = reduce_pio2(x);
  switch (red.q & 3u) {
    case 0u: return sin_poly(red.hi, red.lo);
    case 1u: return cos_poly(red.hi, red.lo);
    case 2u: return -sin_poly(red.hi, red.lo);
    default: return -cos_poly(red.hi, red.lo);
  }
}

float cos(float x) {
  const std::uint32_t ax = to_bits(x) & kAbsMask;
  if (ax >= kInfBits) return quiet_nan();
  if (ax <= kPio4Bits) return cos_poly(x, 0.0f);  // cos_poly(+-0) == 1
  const Reduced red = reduce_pio2(x);
  switch (red.q & 3u) {
    case 0u: return cos_poly(red.hi, red.lo);
    case 1u: return -sin_poly(red.hi, red.lo);
    case 2u: return -cos_poly(red.hi, red.lo);
    default: return sin_poly(red.hi, red.lo);
  }
}

}  // namespace dmath
}  // namespace nasdqn
