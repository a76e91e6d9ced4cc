// Tests for nasdqn::dmath (lib/include/nasdqn/dmath.h).
//
// Accuracy is measured against libm in double precision (libm is fine here:
// the reference only has to be accurate, not reproducible). The error of a
// float result is expressed in ulps of the correctly rounded reference,
// i.e. |got - ref| / ulp(float(ref)), with ulp(subnormal) = 2^-149.
//
// Measured maxima. The grids below report their own maxima with MESSAGE (run
// with -s); an exhaustive scan over every float of each domain (done
// offline, too slow for a unit test) gave:
//
//   function  domain                                  max error
//   sin       every finite x (|x| <= 1e5: 0.81)        0.819 ulp
//   cos       every finite x (|x| <= 1e5: 0.81)        0.814 ulp
//   exp       [-104, 88.72], incl. subnormal results   0.862 ulp
//             (those in ulps of 2^-149)
//   expm1     [-18, 88.72] (-1 below)                  0.952 ulp
//   log       every positive float, incl. subnormals   0.955 ulp
//   tanh      [-10, 10] (+-1 exactly beyond 9)         1.085 ulp
//   sqrt      all x                                    correctly rounded
//
// The asserted bounds are the smallest integers the implementation meets.
//
// Cross-compiler bit identity is the golden test's job; this file only adds
// the FMA canary that proves the build disables floating-point contraction.

#include "nasdqn/dmath.h"

#include "dmath_lanes.h"  // lib/src: the lane-parallel tanh of the kernels

#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <vector>

namespace dm = nasdqn::dmath;

namespace {

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

float float_of(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

const float kInf = std::numeric_limits<float>::infinity();
const float kNan = std::numeric_limits<float>::quiet_NaN();
const std::uint32_t kCanonicalNan = 0x7FC00000u;

// ulp of a finite float r: the spacing of floats at |r|'s binade.
double ulp_of(float r) {
  const double a = std::fabs(static_cast<double>(r));
  if (a < static_cast<double>(FLT_MIN)) return std::ldexp(1.0, -149);
  int e = 0;
  std::frexp(a, &e);  // a = f * 2^e, f in [0.5, 1)
  return std::ldexp(1.0, e - 24);
}

// Error of `got` in ulps of the correctly rounded `ref`.
double ulp_error(float got, double ref) {
  if (std::isnan(got) || std::isnan(ref)) {
    return (std::isnan(got) && std::isnan(ref)) ? 0.0 : HUGE_VAL;
  }
  const float rounded = static_cast<float>(ref);
  if (std::isinf(rounded) || std::isinf(got)) {
    if (got == rounded) return 0.0;
    // One side overflowed: measure against the largest finite float's ulp.
    if (std::isinf(got)) return HUGE_VAL;
    return std::fabs(static_cast<double>(got) - ref) / ulp_of(FLT_MAX);
  }
  return std::fabs(static_cast<double>(got) - ref) / ulp_of(rounded);
}

struct MaxErr {
  double max_ulp = 0.0;
  float worst_x = 0.0f;
  long count = 0;

  void add(float x, float got, double ref) {
    const double e = ulp_error(got, ref);
    ++count;
    if (e > max_ulp) {
      max_ulp = e;
      worst_x = x;
    }
  }
  void merge(const MaxErr& o) {
    count += o.count;
    if (o.max_ulp > max_ulp) {
      max_ulp = o.max_ulp;
      worst_x = o.worst_x;
    }
  }
};

void report(const char* what, const MaxErr& m) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-34s max %.4f ulp at x = %.9g (%ld points)", what, m.max_ulp,
                static_cast<double>(m.worst_x), m.count);
  MESSAGE(buf);
}

// n + 1 points a, ..., b evenly spaced (computed in double, rounded to float).
template <typename F>
void for_uniform(double a, double b, long n, F&& f) {
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n);
    f(static_cast<float>(a + (b - a) * t));
  }
}

// n + 1 points +-2^lo2 ... +-2^hi2, geometrically spaced, both signs.
template <typename F>
void for_log_spaced_both_signs(double lo2, double hi2, long n, F&& f) {
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n);
    const float x = static_cast<float>(std::exp2(lo2 + (hi2 - lo2) * t));
    f(x);
    f(-x);
  }
}

// Every `stride`-th float bit pattern in [lo, hi]: uniform in the exponent,
// i.e. log-spaced over the whole range, with every binade sampled.
template <typename F>
void for_bit_patterns(std::uint32_t lo, std::uint32_t hi, std::uint32_t stride, F&& f) {
  for (std::uint64_t u = lo; u <= hi; u += stride) f(float_of(static_cast<std::uint32_t>(u)));
}

bool same_bits(float a, float b) { return bits_of(a) == bits_of(b); }

// --- FMA canary helper ------------------------------------------------------
// a*b + c with a = b = 1 + 2^-12, c = -(1 + 2^-11): the exact product is
// 1 + 2^-11 + 2^-24, which rounds (a tie, to even) to 1 + 2^-11, so the
// unfused result is exactly 0. A fused multiply-add keeps the 2^-24 and
// returns 2^-24 instead. This TU is compiled with -ffp-contract=off (as are
// lib/src/dmath_*.cpp); if that flag is lost, the compiler may fuse this expression.
float mul_add_unfused(float a, float b, float c) { return a * b + c; }

}  // namespace

// ===========================================================================
// Accuracy.

TEST_CASE("dmath: sin/cos accuracy on [-pi, pi]") {
  MaxErr s, c;
  for_uniform(-3.14159265358979, 3.14159265358979, 1L << 20, [&](float x) {
    s.add(x, dm::sin(x), std::sin(static_cast<double>(x)));
    c.add(x, dm::cos(x), std::cos(static_cast<double>(x)));
  });
  // Small arguments, where sin x ~ x must keep full relative accuracy.
  for_log_spaced_both_signs(-40.0, 0.0, 1L << 16, [&](float x) {
    s.add(x, dm::sin(x), std::sin(static_cast<double>(x)));
    c.add(x, dm::cos(x), std::cos(static_cast<double>(x)));
  });
  report("sin on [-pi, pi]", s);
  report("cos on [-pi, pi]", c);
  CHECK(s.max_ulp <= 1.0);
  CHECK(c.max_ulp <= 1.0);
}

TEST_CASE("dmath: sin/cos accuracy on [-1e4, 1e4] and up to 1e5") {
  MaxErr s, c;
  for_uniform(-1e4, 1e4, 1L << 20, [&](float x) {
    s.add(x, dm::sin(x), std::sin(static_cast<double>(x)));
    c.add(x, dm::cos(x), std::cos(static_cast<double>(x)));
  });
  for_uniform(1e4, 1e5, 1L << 18, [&](float x) {
    s.add(x, dm::sin(x), std::sin(static_cast<double>(x)));
    c.add(x, dm::cos(x), std::cos(static_cast<double>(x)));
  });
  // Floats closest to multiples of pi/2 below 1e5 (found offline): |r| is
  // down to 2^-27.8 there, the hardest cases for the range reduction.
  const float hard[] = {252.898208618f, 505.796417236f, 4.71238899f,  52516.4336f,
                        1011.59283f,    9.42477798f,    2023.18567f,  14.1371670f};
  for (float h : hard) {
    for (float x : {h, -h}) {
      s.add(x, dm::sin(x), std::sin(static_cast<double>(x)));
      c.add(x, dm::cos(x), std::cos(static_cast<double>(x)));
    }
  }
  report("sin on [-1e4, 1e4] + [1e4, 1e5]", s);
  report("cos on [-1e4, 1e4] + [1e4, 1e5]", c);
  CHECK(s.max_ulp <= 1.0);
  CHECK(c.max_ulp <= 1.0);
}

TEST_CASE("dmath: sin/cos beyond 1e5 are finite (and in fact accurate)") {
  // The header only promises finite results beyond 1e5; the implementation
  // switches to an exact integer (Payne-Hanek) reduction above 2^17 and
  // stays accurate, which is checked here too.
  MaxErr s, c;
  bool all_bounded = true;
  for_bit_patterns(bits_of(1e5f), 0x7F7FFFFFu, 3001u, [&](float x) {
    const float sv = dm::sin(x);
    const float cv = dm::cos(x);
    all_bounded = all_bounded && std::fabs(sv) <= 1.0f && std::fabs(cv) <= 1.0f;
    s.add(x, sv, std::sin(static_cast<double>(x)));
    c.add(x, cv, std::cos(static_cast<double>(x)));
  });
  report("sin on [1e5, FLT_MAX] (log-spaced)", s);
  report("cos on [1e5, FLT_MAX] (log-spaced)", c);
  CHECK(all_bounded);
  CHECK(std::isfinite(dm::sin(FLT_MAX)));
  CHECK(std::isfinite(dm::cos(-FLT_MAX)));
  CHECK(s.max_ulp <= 1.0);
  CHECK(c.max_ulp <= 1.0);
}

TEST_CASE("dmath: exp accuracy") {
  MaxErr m;
  for_uniform(-87.0, 88.0, 1L << 20, [&](float x) {
    m.add(x, dm::exp(x), std::exp(static_cast<double>(x)));
  });
  for_log_spaced_both_signs(-40.0, 0.0, 1L << 14, [&](float x) {
    m.add(x, dm::exp(x), std::exp(static_cast<double>(x)));
  });
  // Up to the overflow threshold: 88.7228317 (0x42B17217) is the largest
  // float whose exp is finite.
  for_bit_patterns(bits_of(88.0f), 0x42B17217u, 7u, [&](float x) {
    m.add(x, dm::exp(x), std::exp(static_cast<double>(x)));
  });
  report("exp on [-87, 88.72]", m);
  CHECK(m.max_ulp <= 1.0);

  // Subnormal results: errors measured in ulps of the subnormal spacing.
  MaxErr sub;
  for_uniform(-103.97, -87.34, 1L << 16, [&](float x) {
    sub.add(x, dm::exp(x), std::exp(static_cast<double>(x)));
  });
  report("exp on [-103.97, -87.34] (subnormal)", sub);
  CHECK(sub.max_ulp <= 1.0);
}

TEST_CASE("dmath: expm1 accuracy") {
  MaxErr m;
  for_uniform(-10.0, 10.0, 1L << 20, [&](float x) {
    m.add(x, dm::expm1(x), std::expm1(static_cast<double>(x)));
  });
  // Dense near 0, where exp(x) - 1 would cancel.
  for_log_spaced_both_signs(-40.0, 0.0, 1L << 17, [&](float x) {
    m.add(x, dm::expm1(x), std::expm1(static_cast<double>(x)));
  });
  for_uniform(-0.75, 0.75, 1L << 17, [&](float x) {
    m.add(x, dm::expm1(x), std::expm1(static_cast<double>(x)));
  });
  // The rest of the finite range: the -1 limit and large k.
  for_uniform(-20.0, 88.72, 1L << 16, [&](float x) {
    m.add(x, dm::expm1(x), std::expm1(static_cast<double>(x)));
  });
  report("expm1 on [-10, 10] (+ near 0, tails)", m);
  CHECK(m.max_ulp <= 1.0);
}

TEST_CASE("dmath: log accuracy") {
  MaxErr m;
  for_uniform(0.0, 1e6, 1L << 20, [&](float x) {
    if (x > 0.0f) m.add(x, dm::log(x), std::log(static_cast<double>(x)));
  });
  // Around 1, where log x ~ x - 1 must keep full relative accuracy.
  for_uniform(0.5, 2.0, 1L << 18, [&](float x) {
    m.add(x, dm::log(x), std::log(static_cast<double>(x)));
  });
  // Subnormals (every 13th pattern) and the whole positive float range,
  // log-spaced.
  for_bit_patterns(1u, 0x007FFFFFu, 13u, [&](float x) {
    m.add(x, dm::log(x), std::log(static_cast<double>(x)));
  });
  for_bit_patterns(0x00800000u, 0x7F7FFFFFu, 2003u, [&](float x) {
    m.add(x, dm::log(x), std::log(static_cast<double>(x)));
  });
  report("log on (0, 1e6] + all positive floats", m);
  CHECK(m.max_ulp <= 1.0);
}

TEST_CASE("dmath: tanh accuracy") {
  MaxErr m;
  for_uniform(-10.0, 10.0, 1L << 20, [&](float x) {
    m.add(x, dm::tanh(x), std::tanh(static_cast<double>(x)));
  });
  for_log_spaced_both_signs(-40.0, 1.0, 1L << 17, [&](float x) {
    m.add(x, dm::tanh(x), std::tanh(static_cast<double>(x)));
  });
  // Around the switch between the series and the 1 - 2/(e+2) form.
  for_uniform(0.5, 0.6, 1L << 16, [&](float x) {
    m.add(x, dm::tanh(x), std::tanh(static_cast<double>(x)));
  });
  report("tanh on [-10, 10] (+ near 0)", m);
  CHECK(m.max_ulp <= 2.0);
}

TEST_CASE("dmath: sqrt is correctly rounded") {
  // For binary32, rounding the double sqrt to float is the correctly
  // rounded float sqrt (53 >= 2*24 + 2, so the double rounding is harmless).
  long mismatches = 0;
  for_bit_patterns(0u, 0x7F7FFFFFu, 4099u, [&](float x) {
    const float want = static_cast<float>(std::sqrt(static_cast<double>(x)));
    if (!same_bits(dm::sqrt(x), want)) ++mismatches;
  });
  CHECK(mismatches == 0);
  CHECK(dm::sqrt(4.0f) == 2.0f);
  CHECK(dm::sqrt(2.0f) == static_cast<float>(std::sqrt(2.0)));
}

// ===========================================================================
// Special values.

TEST_CASE("dmath: NaN in, canonical NaN out") {
  const float nans[] = {kNan, -kNan, float_of(0x7F800001u) /* signalling */,
                        float_of(0xFFC12345u)};
  for (float n : nans) {
    CHECK(bits_of(dm::sin(n)) == kCanonicalNan);
    CHECK(bits_of(dm::cos(n)) == kCanonicalNan);
    CHECK(bits_of(dm::exp(n)) == kCanonicalNan);
    CHECK(bits_of(dm::expm1(n)) == kCanonicalNan);
    CHECK(bits_of(dm::log(n)) == kCanonicalNan);
    CHECK(bits_of(dm::tanh(n)) == kCanonicalNan);
    CHECK(bits_of(dm::sqrt(n)) == kCanonicalNan);
  }
}

TEST_CASE("dmath: sin/cos special values") {
  CHECK(bits_of(dm::sin(kInf)) == kCanonicalNan);
  CHECK(bits_of(dm::sin(-kInf)) == kCanonicalNan);
  CHECK(bits_of(dm::cos(kInf)) == kCanonicalNan);
  CHECK(bits_of(dm::cos(-kInf)) == kCanonicalNan);
  CHECK(bits_of(dm::sin(0.0f)) == 0x00000000u);
  CHECK(bits_of(dm::sin(-0.0f)) == 0x80000000u);  // sin(-0) = -0 by bit
  CHECK(dm::cos(0.0f) == 1.0f);
  CHECK(dm::cos(-0.0f) == 1.0f);
  // Subnormals and tiny values: sin x = x, cos x = 1.
  for (std::uint32_t u : {0x00000001u, 0x00400000u, 0x007FFFFFu, 0x00800000u, 0x39000000u}) {
    const float x = float_of(u);
    CHECK(same_bits(dm::sin(x), x));
    CHECK(same_bits(dm::sin(-x), -x));
    CHECK(dm::cos(x) == 1.0f);
  }
  // Exact symmetry: sin is odd and cos even, bit for bit.
  bool odd = true, even = true;
  for_bit_patterns(0u, 0x7F7FFFFFu, 65537u, [&](float x) {
    odd = odd && same_bits(dm::sin(-x), -dm::sin(x));
    even = even && same_bits(dm::cos(-x), dm::cos(x));
  });
  CHECK(odd);
  CHECK(even);
}

TEST_CASE("dmath: exp special values and limits") {
  CHECK(dm::exp(kInf) == kInf);
  CHECK(bits_of(dm::exp(-kInf)) == 0u);  // +0
  CHECK(dm::exp(0.0f) == 1.0f);
  CHECK(dm::exp(-0.0f) == 1.0f);
  CHECK(dm::exp(1.0f) == static_cast<float>(std::exp(1.0)));
  // Overflow: 0x42B17217 = 88.7228317 is the last finite result.
  CHECK(std::isfinite(dm::exp(float_of(0x42B17217u))));
  CHECK(dm::exp(float_of(0x42B17218u)) == kInf);
  CHECK(dm::exp(88.8f) == kInf);
  CHECK(dm::exp(89.0f) == kInf);
  CHECK(dm::exp(1000.0f) == kInf);
  CHECK(dm::exp(FLT_MAX) == kInf);
  // Underflow: the result goes through the subnormals down to 0; exp(x)
  // rounds to 0 below ln(2^-150) = -103.972.
  CHECK(dm::exp(-87.0f) > FLT_MIN);
  CHECK(dm::exp(-88.0f) < FLT_MIN);          // subnormal
  CHECK(dm::exp(-88.0f) > 0.0f);
  CHECK(dm::exp(-103.0f) > 0.0f);            // a few times 2^-149
  CHECK(bits_of(dm::exp(-103.279f)) == 1u);  // ~2^-149, the smallest subnormal
  CHECK(bits_of(dm::exp(-103.98f)) == 0u);
  CHECK(bits_of(dm::exp(-104.0f)) == 0u);
  CHECK(bits_of(dm::exp(-1000.0f)) == 0u);
  CHECK(bits_of(dm::exp(-FLT_MAX)) == 0u);
  // Tiny arguments: exp(x) = 1 (or its neighbour for x just above 2^-24).
  CHECK(dm::exp(1e-10f) == 1.0f);
  CHECK(dm::exp(-1e-10f) == 1.0f);
  CHECK(dm::exp(float_of(0x00000001u)) == 1.0f);
}

TEST_CASE("dmath: expm1 special values and limits") {
  CHECK(dm::expm1(kInf) == kInf);
  CHECK(dm::expm1(-kInf) == -1.0f);
  CHECK(bits_of(dm::expm1(0.0f)) == 0x00000000u);
  CHECK(bits_of(dm::expm1(-0.0f)) == 0x80000000u);
  for (std::uint32_t u : {0x00000001u, 0x00800000u, 0x30000000u, 0x32FFFFFFu}) {
    const float x = float_of(u);
    CHECK(same_bits(dm::expm1(x), x));
    CHECK(same_bits(dm::expm1(-x), -x));
  }
  CHECK(dm::expm1(-17.5f) == -1.0f);
  CHECK(dm::expm1(-20.0f) == -1.0f);
  CHECK(dm::expm1(-FLT_MAX) == -1.0f);
  CHECK(dm::expm1(-16.0f) > -1.0f);  // e^-16 = 1.1e-7 is still visible
  CHECK(std::isfinite(dm::expm1(float_of(0x42B17217u))));
  CHECK(dm::expm1(float_of(0x42B17218u)) == kInf);
  CHECK(dm::expm1(100.0f) == kInf);
  CHECK(dm::expm1(FLT_MAX) == kInf);
}

TEST_CASE("dmath: log special values and limits") {
  CHECK(dm::log(0.0f) == -kInf);
  CHECK(dm::log(-0.0f) == -kInf);
  CHECK(bits_of(dm::log(-1.0f)) == kCanonicalNan);
  CHECK(bits_of(dm::log(-FLT_MIN)) == kCanonicalNan);
  CHECK(bits_of(dm::log(-float_of(1u))) == kCanonicalNan);  // negative subnormal
  CHECK(bits_of(dm::log(-kInf)) == kCanonicalNan);
  CHECK(dm::log(kInf) == kInf);
  CHECK(bits_of(dm::log(1.0f)) == 0u);  // +0
  CHECK(dm::log(2.0f) == static_cast<float>(std::log(2.0)));
  CHECK(dm::log(0.5f) == static_cast<float>(std::log(0.5)));
  // Extremes of the range, including subnormal inputs (scaled internally).
  const float extremes[] = {float_of(1u), float_of(2u), float_of(0x00400000u), float_of(0x007FFFFFu),
                            FLT_MIN, FLT_MAX};
  for (float x : extremes) {
    CHECK(ulp_error(dm::log(x), std::log(static_cast<double>(x))) <= 1.0);
  }
  CHECK(dm::log(float_of(1u)) < -103.0f);
  CHECK(dm::log(FLT_MAX) > 88.7f);
}

TEST_CASE("dmath: tanh special values, saturation and oddness") {
  CHECK(dm::tanh(kInf) == 1.0f);
  CHECK(dm::tanh(-kInf) == -1.0f);
  CHECK(bits_of(dm::tanh(0.0f)) == 0x00000000u);
  CHECK(bits_of(dm::tanh(-0.0f)) == 0x80000000u);
  for (std::uint32_t u : {0x00000001u, 0x00800000u, 0x38000000u, 0x397FFFFFu}) {
    const float x = float_of(u);
    CHECK(same_bits(dm::tanh(x), x));
    CHECK(same_bits(dm::tanh(-x), -x));
  }
  // Saturation to exactly +-1 for |x| > 9.
  bool saturated = true;
  for_bit_patterns(0x41100001u /* next float after 9 */, 0x7F7FFFFFu, 9973u, [&](float x) {
    saturated = saturated && dm::tanh(x) == 1.0f && dm::tanh(-x) == -1.0f;
  });
  CHECK(saturated);
  CHECK(dm::tanh(9.0f) < 1.0f);  // 1 - 3.05e-8 still rounds below 1
  // Odd bit for bit, and never outside [-1, 1].
  bool odd = true, bounded = true;
  for_bit_patterns(0u, 0x7F7FFFFFu, 65537u, [&](float x) {
    const float t = dm::tanh(x);
    odd = odd && same_bits(dm::tanh(-x), -t);
    bounded = bounded && t >= 0.0f && t <= 1.0f;
  });
  for_uniform(0.0, 10.0, 1L << 16, [&](float x) {
    const float t = dm::tanh(x);
    odd = odd && same_bits(dm::tanh(-x), -t);
    bounded = bounded && t >= 0.0f && t <= 1.0f;
  });
  CHECK(odd);
  CHECK(bounded);
}

TEST_CASE("dmath: tanh_array (the kernels' lane-parallel tanh) equals dmath::tanh bit for bit") {
  // Every 257th bit pattern over all 2^32 (both signs, subnormals, the
  // branch points' neighbourhoods by density, +-Inf, NaNs with payloads),
  // then the edges of each path, in arrays whose lengths leave every
  // possible tail for the scalar remainder. An exhaustive scan of all 2^32
  // inputs (offline, SSE2, AVX2, AVX-512 and clang builds) found no
  // difference.
  std::vector<float> xs;
  for (std::uint64_t u = 0; u < (std::uint64_t{1} << 32); u += 257u) xs.push_back(float_of(static_cast<std::uint32_t>(u)));
  for (const std::uint32_t edge : {0x39800000u, 0x3F0C9F54u, 0x41100000u, 0x7F800000u, 0x3F800000u, 0x41080000u}) {
    for (std::uint32_t d = 0; d < 64u; ++d) {
      xs.push_back(float_of(edge + d - 32u));
      xs.push_back(float_of((edge + d - 32u) | 0x80000000u));
    }
  }
  xs.push_back(float_of(0x7FC00001u));
  xs.push_back(float_of(0xFFFFFFFFu));
  std::size_t mismatches = 0;
  std::uint32_t first = 0;
  std::vector<float> got = xs;
  dm::tanh_array(got.data(), got.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (!same_bits(got[k], dm::tanh(xs[k]))) {
      if (mismatches++ == 0) first = bits_of(xs[k]);
    }
  }
  CAPTURE(first);
  CHECK(mismatches == 0);
  // Short arrays: every length up to 40, from 24 starting points, so every
  // remainder of every vector width meets the scalar tail.
  bool tails = true;
  for (std::size_t len = 0; len <= 40; ++len) {
    for (std::size_t off = 0; off < 24; ++off) {
      std::vector<float> part(xs.begin() + static_cast<std::ptrdiff_t>(1000 + off * 7),
                              xs.begin() + static_cast<std::ptrdiff_t>(1000 + off * 7 + len));
      const std::vector<float> orig = part;
      dm::tanh_array(part.data(), part.size());
      for (std::size_t k = 0; k < len; ++k) tails = tails && same_bits(part[k], dm::tanh(orig[k]));
    }
  }
  CHECK(tails);
}

TEST_CASE("dmath: sqrt special values") {
  CHECK(bits_of(dm::sqrt(0.0f)) == 0x00000000u);
  CHECK(bits_of(dm::sqrt(-0.0f)) == 0x80000000u);  // IEEE: sqrt(-0) = -0
  CHECK(dm::sqrt(kInf) == kInf);
  CHECK(bits_of(dm::sqrt(-kInf)) == kCanonicalNan);
  CHECK(bits_of(dm::sqrt(-1.0f)) == kCanonicalNan);
  CHECK(bits_of(dm::sqrt(-float_of(1u))) == kCanonicalNan);
  CHECK(dm::sqrt(float_of(1u)) == static_cast<float>(std::sqrt(static_cast<double>(float_of(1u)))));
}

// ===========================================================================
// Build canary.

TEST_CASE("dmath: FMA canary (floating-point contraction is disabled)") {
  volatile float a = 1.0f + 1.0f / 4096.0f;   // 1 + 2^-12
  volatile float b = 1.0f + 1.0f / 4096.0f;
  volatile float c = -(1.0f + 1.0f / 2048.0f);  // -(1 + 2^-11)
  const float fa = a, fb = b, fc = c;
  const float r = mul_add_unfused(fa, fb, fc);
  // A fused result would be 2^-24 = 5.96e-8.
  CHECK(bits_of(r) == 0u);
  // The same expression inline in this function.
  const float r2 = fa * fb + fc;
  CHECK(bits_of(r2) == 0u);
}
