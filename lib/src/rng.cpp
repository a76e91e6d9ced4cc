#include "nasdqn/rng.h"

#include "nasdqn/dmath.h"

namespace nasdqn {

std::uint64_t splitmix64_next(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Rng rng_from_seed(std::uint64_t seed) {
  Rng rng{};
  std::uint64_t sm = seed;
  const std::uint64_t a = splitmix64_next(&sm);
  const std::uint64_t b = splitmix64_next(&sm);
  rng.s[0] = static_cast<std::uint32_t>(a);
  rng.s[1] = static_cast<std::uint32_t>(a >> 32);
  rng.s[2] = static_cast<std::uint32_t>(b);
  rng.s[3] = static_cast<std::uint32_t>(b >> 32);
  // splitmix64 outputs are a bijection of their input, so two consecutive
  // zero outputs cannot happen; the guard keeps the invariant explicit.
  if ((rng.s[0] | rng.s[1] | rng.s[2] | rng.s[3]) == 0u) rng.s[0] = 1u;
  return rng;
}

Rng rng_for_stream(std::uint64_t master_seed, RngStream stream) {
  // Mix the stream id through splitmix64 first so that neighbouring seeds and
  // neighbouring stream ids do not produce related generator states.
  std::uint64_t sm = static_cast<std::uint64_t>(stream) * 0xD1B54A32D192ED03ull;
  const std::uint64_t stream_key = splitmix64_next(&sm);
  return rng_from_seed(master_seed ^ stream_key);
}

namespace {
inline std::uint32_t rotl(std::uint32_t x, int k) {
  return (x << k) | (x >> (32 - k));
}
}  // namespace

std::uint32_t rng_next_u32(Rng& rng) {
  std::uint32_t* s = rng.s;
  const std::uint32_t result = rotl(s[1] * 5u, 7) * 9u;
  const std::uint32_t t = s[1] << 9;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 11);
  return result;
}

float rng_uniform01(Rng& rng) {
  // 24 bits fill a float mantissa exactly: the conversion and the scaling by
  // a power of two are both exact, so the value is the same everywhere.
  const std::uint32_t top = rng_next_u32(rng) >> 8;
  return static_cast<float>(top) * 5.9604644775390625e-8f;  // 2^-24
}

float rng_uniform(Rng& rng, float lo, float hi) {
  const float u = rng_uniform01(rng);
  const float span = hi - lo;
  return lo + span * u;
}

std::uint32_t rng_below(Rng& rng, std::uint32_t bound) {
  if (bound <= 1u) return 0u;
  std::uint64_t m = static_cast<std::uint64_t>(rng_next_u32(rng)) * bound;
  std::uint32_t low = static_cast<std::uint32_t>(m);
  if (low < bound) {
    // (2^32 - bound) mod bound, computed in 32-bit unsigned arithmetic.
    const std::uint32_t threshold = (0u - bound) % bound;
    while (low < threshold) {
      m = static_cast<std::uint64_t>(rng_next_u32(rng)) * bound;
      low = static_cast<std::uint32_t>(m);
    }
  }
  return static_cast<std::uint32_t>(m >> 32);
}

float rng_normal(Rng& rng) {
  // Marsaglia polar method: only log and sqrt, both our own / exact IEEE.
  // The second variate of each accepted pair is dropped on purpose so the
  // generator carries no hidden cached value (simpler checkpoints).
  for (;;) {
    const float u = rng_uniform01(rng) * 2.0f - 1.0f;
    const float v = rng_uniform01(rng) * 2.0f - 1.0f;
    const float s = u * u + v * v;
    if (s >= 1.0f || s == 0.0f) continue;
    const float factor = dmath::sqrt(-2.0f * dmath::log(s) / s);
    return u * factor;
  }
}

}  // namespace nasdqn
