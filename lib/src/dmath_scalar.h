// What the scalar dmath files share (dmath_trig.cpp, dmath_exp_log.cpp,
// dmath_tanh.cpp, dmath_sqrt.cpp; the functions are declared in
// nasdqn/dmath.h): the rules they follow, the compile-mode checks that hold
// them to it, and the bit-level helpers. The float arithmetic they share
// with the lane-parallel tanh is dmath_core.h's.
//
// Rules these files follow, and why:
//  * Only IEEE-754 binary32 +, -, *, / (plus std::sqrt(float) in
//    dmath::sqrt), integer arithmetic and bit copies. Each of those is exactly
//    specified, so the result depends only on the order of operations.
//  * That order is fixed by the source: every polynomial is written out in
//    Horner form with explicit parentheses, and the file must be compiled
//    with -ffp-contract=off so no a*b+c is fused into an FMA (an FMA rounds
//    once instead of twice and would change the bits on FMA-capable targets).
//    -ffast-math (which licenses reassociation) is rejected below.
//  * No double: the Cortex-M4F FPU is single precision only.
//  * Float -> int conversions only happen on values already known to be
//    small integers (x86 and ARM disagree on out-of-range / NaN inputs).
//  * Rounding to the nearest integer uses the "add and subtract 1.5 * 2^23"
//    trick: for |v| < 2^22, v + 1.5*2^23 lies in [2^23, 2^24) where the float
//    spacing is exactly 1, so the addition rounds v to an integer (ties to
//    even, the IEEE default mode) and the subtraction is exact. The compiler
//    may not fold (v + M) - M into v without -ffast-math.
//  * Every NaN result is the canonical quiet NaN 0x7FC00000 (also for NaN
//    inputs: the payload is dropped). NaNs produced by hardware arithmetic
//    are not portable: x86 generates 0xFFC00000, ARM 0x7FC00000, and payload
//    propagation rules differ, so no NaN is ever created by arithmetic here.
//  * Subnormals are produced and consumed (exp/expm1 results below 2^-126,
//    log of subnormal inputs). A target that runs its FPU in flush-to-zero
//    mode will differ from the others in exactly those cases.
//
// Polynomial coefficients are Taylor coefficients (1/n!, 2/(2n+1)) rounded
// to nearest float, with enough terms that truncation is far below half an
// ulp on the reduced interval; measured errors are in tests/test_dmath.cpp.
#pragma once

#include <cfloat>
#include <cstdint>
#include <cstring>

#if defined(__FAST_MATH__)
#error "dmath must not be compiled with -ffast-math (it relies on exact IEEE semantics)"
#endif
#if defined(FLT_EVAL_METHOD) && (FLT_EVAL_METHOD == 1 || FLT_EVAL_METHOD == 2)
#error "dmath needs float expressions evaluated in float (FLT_EVAL_METHOD 0), e.g. SSE not x87"
#endif
#if defined(__clang__)
// Belt and braces: the build passes -ffp-contract=off; this also keeps clang
// from contracting under its default -ffp-contract=on (clang's =fast ignores
// pragmas). GCC has no such pragma and relies on the command-line flag. At
// file scope here, it holds to the end of every .cpp that includes this.
#pragma clang fp contract(off)
#endif

namespace nasdqn {
namespace dmath {
namespace scalar {

inline std::uint32_t to_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

inline float from_bits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

constexpr std::uint32_t kSignMask = 0x80000000u;
constexpr std::uint32_t kAbsMask = 0x7FFFFFFFu;
constexpr std::uint32_t kInfBits = 0x7F800000u;
constexpr std::uint32_t kQuietNanBits = 0x7FC00000u;

inline float quiet_nan() { return from_bits(kQuietNanBits); }
inline float pos_inf() { return from_bits(kInfBits); }
inline float neg_inf() { return from_bits(kInfBits | kSignMask); }
inline bool is_nan_bits(std::uint32_t u) { return (u & kAbsMask) > kInfBits; }

// 2^n for n in [-126, 127], built from the exponent field (always exact).
inline float pow2i(int n) {
  return from_bits(static_cast<std::uint32_t>(n + 127) << 23);
}

}  // namespace scalar
}  // namespace dmath
}  // namespace nasdqn
