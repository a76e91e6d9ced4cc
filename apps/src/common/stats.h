// Statistics across seeds: a handful of runs per agent, so every estimator
// here is spelled out (which std, which quantile, which bootstrap) and the
// report says which one it used.
//
// Empty input gives NaN rather than 0 so that "no data" can never be read as
// a measured value; the writers turn NaN into an empty cell or JSON null.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nasdqn_app {

// Arithmetic mean, summed in input order. NaN when empty.
double mean_of(const std::vector<double>& values);

// Standard deviation with divisor n-1 (the spread between seeds). NaN when
// fewer than 2 values.
double sample_std(const std::vector<double>& values);

// Standard deviation with divisor n (the spread within one run's window).
// NaN when empty.
double population_std(const std::vector<double>& values);

// Quantile of already sorted values by linear interpolation between order
// statistics at h = (n-1)p (Hyndman & Fan type 7, the numpy/R default).
double sorted_quantile(const std::vector<double>& sorted, double p);

// Interquartile mean: the mean of the middle 50% of the sorted values. Each
// value owns a unit interval [i, i+1) of the ranks 0..n; the middle half is
// [n/4, 3n/4], and each value is weighted by how much of its interval lies
// inside it. For n divisible by 4 this drops the lowest and highest n/4
// values; otherwise the two boundary values count fractionally (n = 5:
// weights 0, .75, 1, .75, 0). The weights always sum to n/2. NaN when empty.
double interquartile_mean(const std::vector<double>& values);

// P(A > B) over all pairs (a in A, b in B): the fraction of pairs with
// a > b, ties counting 0.5. NaN when either side is empty.
double probability_greater(const std::vector<double>& a, const std::vector<double>& b);

struct BootstrapConfig {
  std::size_t resamples = 10000;
  double confidence = 0.95;   // central interval: quantiles (1-c)/2 and (1+c)/2
  std::uint64_t seed = 0x6e61732d64716e00ull;  // fed to nasdqn::rng_from_seed
};

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Percentile bootstrap CI of the mean: `resamples` resamples of n values
// drawn with replacement (indices from nasdqn::rng_below, so the interval is
// the same on every compiler and standard library), their means sorted, and
// the (1-c)/2 and (1+c)/2 quantiles taken with sorted_quantile. NaN bounds
// when empty; a single value gives the zero-width interval at that value.
Interval bootstrap_mean_ci(const std::vector<double>& values, const BootstrapConfig& config);

// Percentile bootstrap CI of probability_greater(a, b), stratified: each
// resample draws a.size() runs of A and b.size() runs of B with
// replacement, independently (A's draws first, then B's, from one stream
// of nasdqn::rng_below), as rliable does for its probability of
// improvement. NaN bounds when either side is empty.
Interval bootstrap_probability_greater_ci(const std::vector<double>& a, const std::vector<double>& b,
                                          const BootstrapConfig& config);

struct BoxStats {
  double min = 0.0, q1 = 0.0, median = 0.0, q3 = 0.0, max = 0.0;  // quartiles: type 7
};
BoxStats box_stats(const std::vector<double>& values);

// FNV-1a of a label, for deriving one bootstrap seed per (agent, metric) so
// an agent's interval does not depend on which other agents were run.
std::uint64_t label_hash(const std::string& text);

}  // namespace nasdqn_app
