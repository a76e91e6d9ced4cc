#include "report/return_metrics.h"

#include <cmath>
#include <cstddef>
#include <limits>

#include "common/stats.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double window_mean(const std::vector<double>& returns, std::size_t first, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = first; i < end; ++i) sum += returns[i];
  return sum / static_cast<double>(end - first);
}

}  // namespace

FinalReturnStats final_return_stats(const std::vector<double>& returns, std::size_t window) {
  FinalReturnStats out{kNaN, kNaN, 0};
  if (returns.empty() || window == 0) return out;
  const std::size_t count = returns.size() < window ? returns.size() : window;
  const std::vector<double> tail(returns.end() - static_cast<std::ptrdiff_t>(count), returns.end());
  out.mean = mean_of(tail);
  out.std = population_std(tail);
  out.count = count;
  return out;
}

double peak_return(const std::vector<double>& returns) {
  if (returns.empty()) return kNaN;
  double peak = returns[0];
  for (const double r : returns) {
    if (std::isnan(r)) return kNaN;  // a diverged run has no meaningful peak
    peak = r > peak ? r : peak;
  }
  return peak;
}

std::optional<std::size_t> episodes_to_threshold(const std::vector<double>& returns,
                                                 std::size_t window, double threshold) {
  if (window == 0 || returns.size() < window) return std::nullopt;
  for (std::size_t end = window; end <= returns.size(); ++end) {
    if (window_mean(returns, end - window, end) > threshold) return end;
  }
  return std::nullopt;
}

std::vector<double> rolling_mean(const std::vector<double>& returns, std::size_t window) {
  std::vector<double> out(returns.size(), kNaN);
  if (window == 0) return out;
  for (std::size_t end = 1; end <= returns.size(); ++end) {
    const std::size_t first = end > window ? end - window : 0;
    out[end - 1] = window_mean(returns, first, end);
  }
  return out;
}

std::vector<std::size_t> count_names(const std::vector<std::string>& per_episode,
                                     const std::vector<std::string>& names) {
  std::vector<std::size_t> counts(names.size(), 0);
  for (const std::string& e : per_episode) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == e) {
        ++counts[k];
        break;
      }
    }
  }
  return counts;
}

}  // namespace nasdqn_app
