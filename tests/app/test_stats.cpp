// Across-seed statistics against hand-computed values.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "common/stats.h"

using namespace nasdqn_app;

TEST_CASE("mean, sample std and population std") {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};  // mean 5, sum of squares 32
  CHECK(mean_of(v) == 5.0);
  CHECK(population_std(v) == doctest::Approx(2.0));
  CHECK(sample_std(v) == doctest::Approx(std::sqrt(32.0 / 7.0)));
  CHECK(sample_std({1.0, 3.0}) == doctest::Approx(std::sqrt(2.0)));
  CHECK(std::isnan(sample_std({3.0})));  // one seed says nothing about spread
  CHECK(std::isnan(mean_of({})));
  CHECK(std::isnan(population_std({})));
}

TEST_CASE("sorted_quantile interpolates between order statistics (type 7)") {
  const std::vector<double> v = {1, 2, 3, 4};
  CHECK(sorted_quantile(v, 0.0) == 1.0);
  CHECK(sorted_quantile(v, 0.25) == doctest::Approx(1.75));
  CHECK(sorted_quantile(v, 0.5) == doctest::Approx(2.5));
  CHECK(sorted_quantile(v, 1.0) == 4.0);
  CHECK(sorted_quantile({7.0}, 0.3) == 7.0);
}

TEST_CASE("IQM with n divisible by 4 drops a quarter at each end") {
  CHECK(interquartile_mean({8, 1, 7, 2, 6, 3, 5, 4}) == doctest::Approx(4.5));  // mean(3,4,5,6)
  CHECK(interquartile_mean({10, 1, 3, 2}) == doctest::Approx(2.5));             // mean(2,3)
}

TEST_CASE("IQM with n not divisible by 4 weights the boundary values") {
  // n = 9: ranks [2.25, 6.75]: 5 and 13 count 3/4, the 3 between fully.
  CHECK(interquartile_mean({1, 3, 5, 7, 9, 11, 13, 15, 17}) ==
        doctest::Approx((0.75 * 5 + 7 + 9 + 11 + 0.75 * 13) / 4.5));
  // n = 5: weights 0, 3/4, 1, 3/4, 0 -> (1.5 + 4 + 6) / 2.5.
  CHECK(interquartile_mean({100, 8, 1, 4, 2}) == doctest::Approx(4.6));
  // n = 3: weights 1/4, 1, 1/4.
  CHECK(interquartile_mean({10, 1, 2}) == doctest::Approx((0.25 * 1 + 2 + 0.25 * 10) / 1.5));
  CHECK(interquartile_mean({1, 9}) == doctest::Approx(5.0));
  CHECK(interquartile_mean({4.25}) == 4.25);
  CHECK(std::isnan(interquartile_mean({})));
}

TEST_CASE("P(beat) counts ties as one half") {
  // (3,3) tie .5, (3,4) 0, (5,3) 1, (5,4) 1 -> 2.5 / 4.
  CHECK(probability_greater({3, 5}, {3, 4}) == doctest::Approx(0.625));
  CHECK(probability_greater({1, 1}, {1, 1}) == doctest::Approx(0.5));
  CHECK(probability_greater({10, 20, 30}, {1, 2, 3}) == 1.0);
  CHECK(probability_greater({1, 2, 3}, {10, 20, 30}) == 0.0);
  CHECK(std::isnan(probability_greater({}, {1})));
}

TEST_CASE("bootstrap CI of a constant sample has zero width at the constant") {
  const Interval ci = bootstrap_mean_ci({7, 7, 7, 7}, BootstrapConfig{});
  CHECK(ci.lo == 7.0);
  CHECK(ci.hi == 7.0);
  const Interval one = bootstrap_mean_ci({3.5}, BootstrapConfig{});
  CHECK(one.lo == 3.5);
  CHECK(one.hi == 3.5);
  CHECK(std::isnan(bootstrap_mean_ci({}, BootstrapConfig{}).lo));
}

TEST_CASE("bootstrap CI of 1..10 contains the mean, lies in the data range, repeats exactly") {
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  BootstrapConfig config;
  config.seed = 12345;
  const Interval a = bootstrap_mean_ci(v, config);
  CHECK(a.lo < 5.5);
  CHECK(a.hi > 5.5);
  CHECK(a.lo >= 1.0);
  CHECK(a.hi <= 10.0);
  // The standard error of the mean is 2.87 / sqrt(10) = 0.91, so a 95%
  // interval is about +-1.8 around 5.5; anything wider is a broken bootstrap.
  CHECK(a.lo > 3.0);
  CHECK(a.hi < 8.0);
  const Interval b = bootstrap_mean_ci(v, config);
  CHECK(a.lo == b.lo);
  CHECK(a.hi == b.hi);
  config.seed = 54321;
  const Interval c = bootstrap_mean_ci(v, config);
  CHECK((c.lo != a.lo || c.hi != a.hi));
  // A wider confidence gives a wider interval from the same resamples.
  config.seed = 12345;
  config.confidence = 0.99;
  const Interval wide = bootstrap_mean_ci(v, config);
  CHECK(wide.lo <= a.lo);
  CHECK(wide.hi >= a.hi);
}

TEST_CASE("box_stats gives type-7 quartiles and the extremes") {
  const BoxStats b = box_stats({4, 1, 3, 2});
  CHECK(b.min == 1.0);
  CHECK(b.q1 == doctest::Approx(1.75));
  CHECK(b.median == doctest::Approx(2.5));
  CHECK(b.q3 == doctest::Approx(3.25));
  CHECK(b.max == 4.0);
}

TEST_CASE("label_hash is 64-bit FNV-1a") {
  CHECK(label_hash("") == 0xcbf29ce484222325ull);
  CHECK(label_hash("a") == 0xaf63dc4c8601ec8cull);
  CHECK(label_hash("nas/final_mean") != label_hash("nas/final_std"));
}

TEST_CASE("bootstrap CI of P(A > B): degenerate cases, a hand-computed one, and determinism") {
  BootstrapConfig config;
  config.resamples = 4000;
  // A beats B in every pair of every resample.
  Interval all = bootstrap_probability_greater_ci({10, 20, 30}, {1, 2, 3}, config);
  CHECK(all.lo == 1.0);
  CHECK(all.hi == 1.0);
  Interval ties = bootstrap_probability_greater_ci({1}, {1}, config);
  CHECK(ties.lo == 0.5);
  CHECK(ties.hi == 0.5);
  // A = {1}, B = {0, 2}: a resample of B is {0,0} (P = 1), {2,2} (P = 0) or
  // mixed (P = 1/2), with chances 1/4, 1/4, 1/2, so the central 95% spans
  // 0 to 1 while the point estimate is 1/2.
  CHECK(probability_greater({1}, {0, 2}) == 0.5);
  Interval mixed = bootstrap_probability_greater_ci({1}, {0, 2}, config);
  CHECK(mixed.lo == 0.0);
  CHECK(mixed.hi == 1.0);
  // Same seed, same interval; an interval around a clear but noisy win
  // contains its point estimate and is narrower than [0, 1].
  const std::vector<double> a = {5, 6, 7, 8, 9, 3}, b = {1, 2, 3, 4, 6, 7};
  const Interval first = bootstrap_probability_greater_ci(a, b, config);
  const Interval again = bootstrap_probability_greater_ci(a, b, config);
  CHECK(first.lo == again.lo);
  CHECK(first.hi == again.hi);
  const double p = probability_greater(a, b);
  CHECK(first.lo <= p);
  CHECK(p <= first.hi);
  CHECK(first.hi - first.lo < 1.0);
  CHECK(first.lo > 0.0);
  Interval none = bootstrap_probability_greater_ci({}, {1}, config);
  CHECK(std::isnan(none.lo));
  CHECK(std::isnan(none.hi));
}
