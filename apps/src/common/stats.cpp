#include "common/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nasdqn/rng.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sum_squared_deviation(const std::vector<double>& values, double mean) {
  double ss = 0.0;
  for (const double v : values) ss += (v - mean) * (v - mean);
  return ss;
}

}  // namespace

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// Two passes (mean, then squared deviations) rather than sum of squares:
// returns near 150 with a small spread would cancel catastrophically.
double sample_std(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  const double m = mean_of(values);
  return std::sqrt(sum_squared_deviation(values, m) / static_cast<double>(values.size() - 1));
}

double population_std(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  const double m = mean_of(values);
  return std::sqrt(sum_squared_deviation(values, m) / static_cast<double>(values.size()));
}

double sorted_quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  if (sorted.size() == 1) return sorted[0];
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  // Equal neighbours give that value exactly (no a + 0*(b-a) rounding).
  if (sorted[lo] == sorted[lo + 1]) return sorted[lo];
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

double interquartile_mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  const double lo = n / 4.0;
  const double hi = 3.0 * n / 4.0;
  double weighted = 0.0;
  double weight_sum = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double a = std::max(static_cast<double>(i), lo);
    const double b = std::min(static_cast<double>(i + 1), hi);
    if (b <= a) continue;
    weighted += (b - a) * sorted[i];
    weight_sum += b - a;
  }
  return weighted / weight_sum;
}

double probability_greater(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return kNaN;
  double wins = 0.0;
  for (const double x : a) {
    for (const double y : b) {
      if (x > y) {
        wins += 1.0;
      } else if (x == y) {
        wins += 0.5;
      }
    }
  }
  return wins / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

Interval bootstrap_mean_ci(const std::vector<double>& values, const BootstrapConfig& config) {
  Interval out{kNaN, kNaN};
  if (values.empty() || config.resamples == 0) return out;
  nasdqn::Rng rng = nasdqn::rng_from_seed(config.seed);
  const auto n = static_cast<std::uint32_t>(values.size());
  std::vector<double> means(config.resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::uint32_t k = 0; k < n; ++k) sum += values[nasdqn::rng_below(rng, n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - config.confidence) / 2.0;
  out.lo = sorted_quantile(means, tail);
  out.hi = sorted_quantile(means, 1.0 - tail);
  return out;
}

Interval bootstrap_probability_greater_ci(const std::vector<double>& a, const std::vector<double>& b,
                                          const BootstrapConfig& config) {
  Interval out{kNaN, kNaN};
  if (a.empty() || b.empty() || config.resamples == 0) return out;
  nasdqn::Rng rng = nasdqn::rng_from_seed(config.seed);
  const auto na = static_cast<std::uint32_t>(a.size());
  const auto nb = static_cast<std::uint32_t>(b.size());
  std::vector<double> ra(na), rb(nb), probabilities(config.resamples);
  for (double& p : probabilities) {
    for (double& x : ra) x = a[nasdqn::rng_below(rng, na)];
    for (double& y : rb) y = b[nasdqn::rng_below(rng, nb)];
    p = probability_greater(ra, rb);
  }
  std::sort(probabilities.begin(), probabilities.end());
  const double tail = (1.0 - config.confidence) / 2.0;
  out.lo = sorted_quantile(probabilities, tail);
  out.hi = sorted_quantile(probabilities, 1.0 - tail);
  return out;
}

BoxStats box_stats(const std::vector<double>& values) {
  BoxStats b{kNaN, kNaN, kNaN, kNaN, kNaN};
  if (values.empty()) return b;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  b.min = sorted.front();
  b.q1 = sorted_quantile(sorted, 0.25);
  b.median = sorted_quantile(sorted, 0.5);
  b.q3 = sorted_quantile(sorted, 0.75);
  b.max = sorted.back();
  return b;
}

std::uint64_t label_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace nasdqn_app
