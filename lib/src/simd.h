// The one place that knows about vector registers: a float vector type from
// the GCC/Clang vector extension, sized to the widest registers the build
// targets, or none.
//
// Vector-extension arithmetic is element-wise IEEE arithmetic, so a lane
// computes exactly what the scalar code would (with -ffp-contract=off no
// multiply-add is fused). Two exceptions keep the plain scalar kernels:
// 32-bit ARM, whose NEON unit flushes subnormals to zero (not IEEE), and
// targets without a vector unit for floats (the Cortex-M4F).
#pragma once

#include <cstddef>
#include <cstring>

namespace nasdqn {
namespace simd {

#if defined(__AVX512F__)
constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
constexpr std::size_t kLanes = 8;
#elif defined(__SSE2__) || defined(__aarch64__)
constexpr std::size_t kLanes = 4;
#else
constexpr std::size_t kLanes = 1;
#endif

#if defined(__arm__) && !defined(__aarch64__)
constexpr bool kEnabled = false;  // ARMv7 NEON is not IEEE: never use it
#else
constexpr bool kEnabled = kLanes > 1;
#endif

typedef float Vec __attribute__((vector_size(kLanes * sizeof(float))));

inline Vec load(const float* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store(float* p, Vec v) { std::memcpy(p, &v, sizeof v); }

// Four-float vectors for the 4x4 block transpose (pure data movement: a
// shuffle copies bits, so no target-dependent rounding can enter). Every
// vector target has them (SSE2, AVX, AVX-512 as xmm, AArch64 NEON);
// __builtin_shufflevector is in clang and in gcc since 12.
#if (defined(__SSE2__) || defined(__aarch64__)) && (defined(__clang__) || __GNUC__ >= 12)
constexpr bool kHasShuffle4 = true;
typedef float Vec4 __attribute__((vector_size(4 * sizeof(float))));

// dst[c * ldd + r] = src[r * lds + c] for r, c in 0..3.
inline void transpose4x4(const float* src, std::size_t lds, float* dst, std::size_t ldd) {
  Vec4 r0, r1, r2, r3;
  std::memcpy(&r0, src, sizeof r0);
  std::memcpy(&r1, src + lds, sizeof r1);
  std::memcpy(&r2, src + 2 * lds, sizeof r2);
  std::memcpy(&r3, src + 3 * lds, sizeof r3);
  const Vec4 t0 = __builtin_shufflevector(r0, r1, 0, 4, 1, 5);
  const Vec4 t1 = __builtin_shufflevector(r0, r1, 2, 6, 3, 7);
  const Vec4 t2 = __builtin_shufflevector(r2, r3, 0, 4, 1, 5);
  const Vec4 t3 = __builtin_shufflevector(r2, r3, 2, 6, 3, 7);
  const Vec4 c0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  const Vec4 c1 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  const Vec4 c2 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  const Vec4 c3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  std::memcpy(dst, &c0, sizeof c0);
  std::memcpy(dst + ldd, &c1, sizeof c1);
  std::memcpy(dst + 2 * ldd, &c2, sizeof c2);
  std::memcpy(dst + 3 * ldd, &c3, sizeof c3);
}
#else
constexpr bool kHasShuffle4 = false;
inline void transpose4x4(const float* src, std::size_t lds, float* dst, std::size_t ldd) {
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 4; ++c) dst[c * ldd + r] = src[r * lds + c];
  }
}
#endif

}  // namespace simd
}  // namespace nasdqn
