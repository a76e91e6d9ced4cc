#include "bench/peak_flops.h"

#include "host/host.h"

namespace nasdqn_app {
namespace {

#if defined(__AVX512F__)
constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
constexpr std::size_t kLanes = 8;
#elif defined(__SSE2__) || defined(__ARM_NEON) || defined(__aarch64__)
constexpr std::size_t kLanes = 4;
#else
constexpr std::size_t kLanes = 1;
#endif

typedef float Vec __attribute__((vector_size(kLanes * sizeof(float))));
constexpr int kChains = 16;

// acc = acc * m + a per chain: one multiply and one add per lane, rounded
// separately (this file is compiled with -ffp-contract=off like the library).
// m < 1 and a small keep every value normal and finite forever.
// The constants come through volatiles: with them known at compile time the
// optimiser may drop the whole loop (it did, with gcc 12 at -O3).
double run_chains(long iterations) {
  volatile float seed_m = 0.9999999f, seed_a = 1e-7f, seed_one = 1.0f;
  const float fm = seed_m, fa = seed_a, one = seed_one;
  Vec acc[kChains];
  Vec m, a;
  for (std::size_t l = 0; l < kLanes; ++l) {
    m[l] = fm;
    a[l] = fa;
  }
  for (int c = 0; c < kChains; ++c) {
    for (std::size_t l = 0; l < kLanes; ++l) acc[c][l] = one + 0.01f * static_cast<float>(c);
  }
  for (long i = 0; i < iterations; ++i) {
    for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * m + a;
  }
  float sum = 0;
  for (int c = 0; c < kChains; ++c) {
    for (std::size_t l = 0; l < kLanes; ++l) sum += acc[c][l];
  }
  return static_cast<double>(sum);
}

}  // namespace

PeakResult measure_peak_flops(double seconds) {
  PeakResult r;
  r.lanes = kLanes;
  volatile double sink = 0;
  long iterations = 1 << 16;
  double best = 0;
  const double until = nasdqn_host::monotonic_seconds() + seconds;
  do {
    const double t0 = nasdqn_host::monotonic_seconds();
    sink = sink + run_chains(iterations);
    const double dt = nasdqn_host::monotonic_seconds() - t0;
    if (dt < 0.05) {
      iterations *= 2;
      continue;
    }
    const double flops = 2.0 * kChains * static_cast<double>(kLanes) * static_cast<double>(iterations);
    const double rate = flops / dt / 1e9;
    best = rate > best ? rate : best;  // the best repetition: least disturbed
  } while (nasdqn_host::monotonic_seconds() < until);
  r.gflop_per_s = best;
  return r;
}

}  // namespace nasdqn_app
