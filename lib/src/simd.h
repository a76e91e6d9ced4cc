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

}  // namespace simd
}  // namespace nasdqn
