// The arithmetic cores of dmath, written once for a scalar float and for a
// vector of floats (simd::Vec): the scalar functions (dmath_exp_log.cpp,
// dmath_tanh.cpp, dmath_trig.cpp) run them on one value, the
// lane-parallel tanh (dmath_lanes.cpp) on a vector of them. A template is
// the same expression tree whatever T is, and vector-extension arithmetic is
// element-wise IEEE arithmetic, so every lane computes the bits the scalar
// function computes (tests/test_dmath.cpp compares them).
//
// Only +, -, *, / on T and float constants (a constant meets a vector as
// that constant in every lane). The branches, the integer work and the
// special values stay with the callers.
#pragma once

namespace nasdqn {
namespace dmath {
namespace core {

// v rounded to the nearest integer (ties to even); requires |v| < 2^22.
constexpr float kRoundMagic = 12582912.0f;  // 1.5 * 2^23
template <typename T>
inline T round_small(T v) {
  return (v + kRoundMagic) - kRoundMagic;
}

// ---------------------------------------------------------------------------
// Error-free transformations (exact in round-to-nearest binary32 without
// FMA, as long as nothing overflows or underflows).

// s + e == a + b exactly, s = fl(a + b) (Knuth's TwoSum; no magnitude
// precondition).
template <typename T>
inline void two_sum(T a, T b, T& s, T& e) {
  s = a + b;
  const T bv = s - a;
  const T av = s - bv;
  e = (a - av) + (b - bv);
}

// Veltkamp split: a == hi + lo exactly, hi and lo have at most 12
// significant bits each, so any product of two halves is exact in float.
template <typename T>
inline void split(T a, T& hi, T& lo) {
  const T c = 4097.0f * a;  // 2^12 + 1
  hi = c - (c - a);
  lo = a - hi;
}

// Returns e such that a*b == p + e exactly, where p = fl(a*b) (Dekker).
template <typename T>
inline T two_prod_err(T a, T b, T p) {
  T ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  return (((ah * bh - p) + ah * bl) + al * bh) + al * bl;
}

// ---------------------------------------------------------------------------
// exp / expm1.

constexpr float kInvLn2 = 1.44269502f;  // 1/ln2 rounded (0x3FB8AA3B)
// ln2 split in two: kLn2Hi keeps only 15 significant bits (0x3F317200, the
// low 9 mantissa bits are zero) so k * kLn2Hi is exact for every |k| < 2^9
// (exp/log never need |k| > 152); kLn2Lo = fl(ln2 - kLn2Hi). Together they
// carry ln2 to ~2^-44, i.e. k*ln2 to ~2^-36 absolute.
constexpr float kLn2Hi = 0.693145752f;     // 0x3F317200
constexpr float kLn2Lo = 1.42860677e-06f;  // 0x35BFBE8E

// Taylor coefficients 1/n! rounded to float.
constexpr float kInvFact2 = 0.5f;
constexpr float kInvFact3 = 0.166666672f;     // 0x3E2AAAAB
constexpr float kInvFact4 = 0.0416666679f;    // 0x3D2AAAAB
constexpr float kInvFact5 = 0.00833333377f;   // 0x3C088889
constexpr float kInvFact6 = 0.00138888892f;   // 0x3AB60B61
constexpr float kInvFact7 = 0.000198412701f;  // 0x39500D01
constexpr float kInvFact8 = 2.48015876e-05f;  // 0x37D00D01
constexpr float kInvFact9 = 2.75573188e-06f;  // 0x3638EF1D

// e^r - 1 for |r| <= 0.5, given as r + rc where rc is a tiny correction
// (|rc| <= ulp(r)): r + r^2 * (1/2! + r/3! + ... + r^7/9!) + rc.
// Truncation: the first omitted term r^10/10! is < 5.5e-10 * |r| at
// |r| = 0.5, about 1% of an ulp. Adding the small terms before r keeps the
// final addition the only rounding that matters.
template <typename T>
inline T expm1_poly(T r, T rc) {
  const T p =
      kInvFact2 +
      r * (kInvFact3 +
           r * (kInvFact4 +
                r * (kInvFact5 +
                     r * (kInvFact6 +
                          r * (kInvFact7 + r * (kInvFact8 + r * kInvFact9))))));
  return r + (rc + (r * r) * p);
}

// The float part of the range reduction shared by exp and expm1:
// x = kf*ln2 + (r + rc) with kf = round(x / ln2), |r| <~ ln2/2, rc the
// rounding error of r. Requires |x| <= 104 so |kf| <= 151. kf*kLn2Hi is
// exact (trailing zeros of kLn2Hi); x - kf*kLn2Hi is exact too: for
// kf != 0, x lies within a factor of 2 of kf*kLn2Hi (Sterbenz).
template <typename T>
inline void exp_reduce(T x, T& kf, T& r, T& rc) {
  kf = round_small(x * kInvLn2);
  const T t = x - kf * kLn2Hi;
  const T c = kf * kLn2Lo;  // < 2.2e-4, its rounding error is ~1e-11
  two_sum(t, -c, r, rc);    // keep the rounding error of t - c
}

// ---------------------------------------------------------------------------
// tanh on |x| (the caller copies the sign back).

// Taylor coefficients of tanh x = x - x^3/3 + 2x^5/15 - 17x^7/315 + ...
// (2^(2n)(2^(2n)-1) B_2n / (2n)!), rounded to float.
constexpr float kTanh3 = -0.333333343f;     // -1/3
constexpr float kTanh5 = 0.13333334f;       //  2/15
constexpr float kTanh7 = -0.0539682545f;    // -17/315
constexpr float kTanh9 = 0.0218694881f;     //  62/2835
constexpr float kTanh11 = -0.00886323582f;  // -1382/155925
constexpr float kTanh13 = 0.00359212793f;   //  21844/6081075
constexpr float kTanh15 = -0.00145583437f;  // -929569/638512875
constexpr float kTanh17 = 0.000590027426f;  //  6404582/10854718875
constexpr float kTanh19 = -0.00023912912f;  // -443861162/1856156927625
constexpr float kTanh21 = 9.69153771e-05f;  //  18888466084/194896477400625

// |x| below which tanh uses the series, 0.549306 = atanh(1/2), as bits.
constexpr unsigned kTanhSeriesBelowBits = 0x3F0C9F54u;

// tanh(ax) for 2^-12 <= ax < atanh(1/2): the Taylor series ax + ax*z*P(z),
// z = ax^2, through x^21 (the first omitted term is < 7.5e-11 relative at
// the top of the range). The quotient form below would be exact in exact
// arithmetic here too, but rounding e, e + 2 and the division each cost up
// to an ulp of the result (measured 2.4 ulp); here the result is ax plus a
// correction of at most 11%, so only the last addition counts.
template <typename T>
inline T tanh_series(T ax) {
  const T z = ax * ax;
  const T p =
      kTanh3 +
      z * (kTanh5 +
           z * (kTanh7 +
                z * (kTanh9 +
                     z * (kTanh11 +
                          z * (kTanh13 +
                               z * (kTanh15 +
                                    z * (kTanh17 + z * (kTanh19 + z * kTanh21))))))));
  return ax + (ax * z) * p;
}

// tanh(ax) = 1 - 2 / (e + 2) = 1 - u for ax >= atanh(1/2), given
// e = expm1(2 ax). u <= 1/2 is a correction to 1, but near the branch point
// it is half the result, so the roundings of e + 2 and of the division are
// compensated (they cost up to 1.4 ulp uncompensated):
//   d + dl == e + 2 exactly (TwoSum),
//   rem = 2 - u0*d exactly (u0*d = pd + pe by two-product; 2 - pd is
//   exact since pd is within a factor 2 of 2),
//   2/(d + dl) ~= u0 + (rem - u0*dl)/d.
// What is left is essentially the error of e, scaled by 2/(e+2) < 1/2.
template <typename T>
inline T tanh_from_expm1(T e) {
  T d, dl;
  two_sum(e, T{} + 2.0f, d, dl);
  const T u0 = 2.0f / d;
  const T pd = u0 * d;
  const T pe = two_prod_err(u0, d, pd);
  const T rem = (2.0f - pd) - pe;
  const T u = u0 + (rem - u0 * dl) / d;
  return 1.0f - u;
}

}  // namespace core
}  // namespace dmath
}  // namespace nasdqn
