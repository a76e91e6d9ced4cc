// dmath::tanh on simd::kLanes values at once: every lane takes every path
// (series, compensated quotient, the special cases) and keeps the one the
// scalar function would have taken, so each lane's bits are the scalar
// function's. The float arithmetic is dmath_core.h's, shared with
// dmath_tanh.cpp and dmath_exp_log.cpp; only the branches become selections and the integer steps of
// expm1 (k, 2^k) become integer lanes. Why it is worth it: the scalar tanh
// costs ~16 ns per value on a 2-core AMD EPYC with AVX-512, which made a tanh
// network several times slower to train than the same ReLU network.
#include "dmath_lanes.h"

#include <cstdint>
#include <cstring>

#include "dmath_core.h"
#include "nasdqn/dmath.h"
#include "simd.h"

namespace nasdqn {
namespace dmath {
namespace {

using simd::Vec;
typedef std::uint32_t UVec __attribute__((vector_size(sizeof(Vec))));
typedef std::int32_t IVec __attribute__((vector_size(sizeof(Vec))));

UVec bits(Vec v) {
  UVec u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

Vec from_bits(UVec u) {
  Vec v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// Lane-wise `mask ? a : b` on bits; mask lanes are all ones or all zeros
// (what a vector comparison yields).
UVec select(UVec mask, UVec a, UVec b) { return (mask & a) | (~mask & b); }

// 2^n per lane for n in [-126, 127] (always exact), as the scalar pow2i.
Vec pow2i(IVec n) { return from_bits(reinterpret_cast<UVec>((n + 127) << 23)); }

// expm1(y) for y in [2 atanh(1/2), 18] (2|x| on the quotient path of tanh):
// the scalar expm1 takes exp_reduce there, with k = round(y / ln2) in
// [2, 26], and of its k-dependent endings only k > 24 and |k| <= 24 occur.
Vec expm1_on_tanh_range(Vec y) {
  Vec kf, r, rc;
  dmath::core::exp_reduce(y, kf, r, rc);
  const IVec k = __builtin_convertvector(kf, IVec);  // exact: small integers
  const Vec q = dmath::core::expm1_poly(r, rc);
  // k > 24: scale_pow2(1 + (q - 2^-k), k) with k1 = k / 2 (k > 0 here).
  const IVec k1 = k >> 1;
  const Vec big = ((1.0f + (q - pow2i(-k))) * pow2i(k1)) * pow2i(k - k1);
  // |k| <= 24: (q + (1 - 2^-k)) * 2^k.
  const Vec mid = (q + (1.0f - pow2i(-k))) * pow2i(k);
  return from_bits(select(reinterpret_cast<UVec>(k > 24), bits(big), bits(mid)));
}

Vec tanh_lanes(Vec x) {
  const UVec ix = bits(x);
  const UVec sign = ix & 0x80000000u;
  const UVec ax_bits = ix & 0x7FFFFFFFu;
  const UVec is_nan = reinterpret_cast<UVec>(ax_bits > 0x7F800000u);
  const UVec saturates = reinterpret_cast<UVec>(ax_bits > 0x41100000u);  // |x| > 9, +-Inf
  const UVec passes = reinterpret_cast<UVec>(ax_bits < 0x39800000u);     // |x| < 2^-12
  const UVec series = reinterpret_cast<UVec>(ax_bits < dmath::core::kTanhSeriesBelowBits);
  // The quotient path on lanes that take it; 1.0 (a valid input) on the
  // others, whose result is thrown away, so no lane converts a NaN or an
  // out-of-range value to an integer.
  const UVec other = is_nan | saturates | passes | series;
  const Vec ax_quotient = from_bits(select(other, bits(Vec{} + 1.0f), ax_bits));
  const Vec t_quotient = dmath::core::tanh_from_expm1(expm1_on_tanh_range(2.0f * ax_quotient));
  // The series likewise on its own lanes only (0.25 elsewhere): the tiny,
  // huge, infinite and NaN lanes would otherwise feed subnormal or
  // overflowing products through it, slow on x86 and raising flags the
  // scalar function never raises; their results are replaced below anyway.
  const Vec ax_series = from_bits(select(series & ~passes, ax_bits, bits(Vec{} + 0.25f)));
  const Vec t_series = dmath::core::tanh_series(ax_series);
  UVec out = select(series, bits(t_series), bits(t_quotient)) | sign;
  out = select(passes, ix, out);
  out = select(saturates, sign | 0x3F800000u, out);
  out = select(is_nan, UVec{} + 0x7FC00000u, out);
  return from_bits(out);
}

}  // namespace

void tanh_array(float* z, std::size_t count) {
  std::size_t k = 0;
  if (simd::kEnabled) {
    for (; k + simd::kLanes <= count; k += simd::kLanes) simd::store(z + k, tanh_lanes(simd::load(z + k)));
  }
  for (; k < count; ++k) z[k] = dmath::tanh(z[k]);
}

}  // namespace dmath
}  // namespace nasdqn
