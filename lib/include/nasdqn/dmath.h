// Deterministic float transcendentals.
//
// libm's sinf/cosf/expf/logf/tanhf differ between C libraries, versions and
// CPUs, so nasdqn carries its own. Each function below is built only from
// IEEE-754 single-precision +, -, *, / (and sqrt where noted) and bit
// manipulation, evaluated in an order fixed by the source; compiled with
// -ffp-contract=off (no fused multiply-add) the result is the same bit
// pattern on every conforming target. The definitions live in
// lib/src/dmath_*.cpp so a user's compile flags can never change them.
//
// Accuracy (asserted by tests/test_dmath.cpp against libm in double):
// see the table in that file; every function is within a few ulp over its
// documented domain and returns the IEEE special values for NaN/Inf.
#pragma once

namespace nasdqn {
namespace dmath {

float sin(float x);    // radians; accurate for |x| <= 1e5, finite beyond
float cos(float x);    // radians; accurate for |x| <= 1e5, finite beyond
float exp(float x);    // overflows to +Inf above ~88.72, 0 below ~-103.97
float expm1(float x);  // exp(x) - 1 without cancellation near 0
float log(float x);    // natural log; -Inf at 0, NaN below 0
float tanh(float x);   // saturates to +-1 for |x| > 9
float sqrt(float x);   // IEEE correctly rounded (forwarded to the hardware)

}  // namespace dmath
}  // namespace nasdqn
