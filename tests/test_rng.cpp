// PRNG known answers, stream independence and distribution checks.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "nasdqn/rng.h"

using namespace nasdqn;

TEST_CASE("splitmix64 matches the published reference sequence from seed 0") {
  std::uint64_t state = 0;
  CHECK(splitmix64_next(&state) == 0xE220A8397B1DCDAFull);
  CHECK(splitmix64_next(&state) == 0x6E789E6AA1B965F4ull);
  CHECK(splitmix64_next(&state) == 0x06C45D188009454Full);
}

TEST_CASE("xoshiro128** matches the reference implementation from state {1,2,3,4}") {
  Rng rng{{1u, 2u, 3u, 4u}};
  const std::uint32_t expected[] = {11520u, 0u, 5927040u, 70819200u, 2031721883u};
  for (std::uint32_t e : expected) CHECK(rng_next_u32(rng) == e);
}

TEST_CASE("seeding goes through splitmix64 (known answer for seed 42)") {
  Rng rng = rng_from_seed(42);
  CHECK(rng.s[0] == 803958421u);   // low word of splitmix64(42) = 0xbdd732262feb6e95
  CHECK(rng.s[1] == 3184996902u);
  CHECK(rng.s[2] == 2993090819u);
  CHECK(rng.s[3] == 686809907u);
  CHECK(rng_next_u32(rng) == 1776835114u);
  CHECK(rng_next_u32(rng) == 4165204688u);
}

TEST_CASE("streams of one seed are distinct and reproducible") {
  const RngStream streams[] = {RngStream::kEnvironment, RngStream::kExploration, RngStream::kReplay,
                               RngStream::kWeightInit, RngStream::kController, RngStream::kProbe,
                               RngStream::kEvaluation};
  std::uint32_t first[7][8];
  for (int s = 0; s < 7; ++s) {
    Rng a = rng_for_stream(1, streams[s]);
    Rng b = rng_for_stream(1, streams[s]);
    for (int k = 0; k < 8; ++k) {
      first[s][k] = rng_next_u32(a);
      CHECK(first[s][k] == rng_next_u32(b));
    }
  }
  for (int s = 0; s < 7; ++s) {
    for (int t = s + 1; t < 7; ++t) {
      int equal = 0;
      for (int k = 0; k < 8; ++k) equal += first[s][k] == first[t][k] ? 1 : 0;
      CHECK(equal == 0);
    }
  }
  // Neighbouring seeds give unrelated environment streams.
  Rng e1 = rng_for_stream(1, RngStream::kEnvironment);
  Rng e2 = rng_for_stream(2, RngStream::kEnvironment);
  CHECK(rng_next_u32(e1) != rng_next_u32(e2));
}

TEST_CASE("streams are uncorrelated: sample correlation of uniforms near 0") {
  Rng a = rng_for_stream(3, RngStream::kEnvironment);
  Rng b = rng_for_stream(3, RngStream::kExploration);
  const int n = 200000;
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  for (int k = 0; k < n; ++k) {
    const double x = rng_uniform01(a), y = rng_uniform01(b);
    sa += x; sb += y; sab += x * y; saa += x * x; sbb += y * y;
  }
  const double cov = sab / n - (sa / n) * (sb / n);
  const double corr = cov / std::sqrt((saa / n - (sa / n) * (sa / n)) * (sbb / n - (sb / n) * (sb / n)));
  CHECK(std::fabs(corr) < 0.01);  // 4.5 sigma for n = 200k
}

TEST_CASE("uniform01 lies in [0, 1) and has mean 1/2") {
  Rng rng = rng_from_seed(9);
  double sum = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const float u = rng_uniform01(rng);
    REQUIRE(u >= 0.0f);
    REQUIRE(u < 1.0f);
    sum += u;
  }
  CHECK(sum / n == doctest::Approx(0.5).epsilon(0.01));
}

TEST_CASE("rng_below is unbiased (chi-square) and within range") {
  for (std::uint32_t bound : {2u, 3u, 7u, 10u}) {
    Rng rng = rng_from_seed(bound);
    const int n = 70000;
    int counts[10] = {};
    for (int k = 0; k < n; ++k) {
      const std::uint32_t v = rng_below(rng, bound);
      REQUIRE(v < bound);
      counts[v] += 1;
    }
    double chi2 = 0;
    const double expect = static_cast<double>(n) / bound;
    for (std::uint32_t v = 0; v < bound; ++v) chi2 += (counts[v] - expect) * (counts[v] - expect) / expect;
    // 99.9th percentile of chi-square with 9 degrees of freedom is 27.9.
    CHECK(chi2 < 27.9);
  }
  // A bound just above 2^31 rejects about half of the raw draws; the result
  // must still be in range and use the high word (values above 2^31 occur).
  Rng rng = rng_from_seed(5);
  bool high = false;
  for (int k = 0; k < 1000; ++k) {
    const std::uint32_t v = rng_below(rng, 0x80000001u);
    REQUIRE(v < 0x80000001u);
    high = high || v > 0x40000000u;
  }
  CHECK(high);
}

TEST_CASE("rng_below(1) returns 0 without consuming a draw") {
  Rng a = rng_from_seed(11), b = rng_from_seed(11);
  CHECK(rng_below(a, 1) == 0u);
  CHECK(rng_next_u32(a) == rng_next_u32(b));
}

TEST_CASE("normal variates have mean 0 and variance 1") {
  Rng rng = rng_from_seed(21);
  const int n = 200000;
  double s = 0, ss = 0, s4 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = rng_normal(rng);
    s += x; ss += x * x; s4 += x * x * x * x;
  }
  const double mean = s / n, var = ss / n - mean * mean;
  CHECK(std::fabs(mean) < 0.01);
  CHECK(var == doctest::Approx(1.0).epsilon(0.015));
  CHECK(s4 / n == doctest::Approx(3.0).epsilon(0.05));  // kurtosis of a normal
}

TEST_CASE("rng_uniform maps [0,1) onto [lo, hi)") {
  Rng rng = rng_from_seed(4);
  for (int k = 0; k < 10000; ++k) {
    const float x = rng_uniform(rng, -0.1f, 0.1f);
    REQUIRE(x >= -0.1f);
    REQUIRE(x < 0.1f);
  }
}
