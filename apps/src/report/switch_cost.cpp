#include "report/switch_cost.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/stats.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mean of episodes first..last (1-based, inclusive), summed in episode order.
double episode_mean(const std::vector<double>& returns, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t ep = first; ep <= last; ++ep) sum += returns[ep - 1];
  return sum / static_cast<double>(last - first + 1);
}

double positive_ratio(double num, double den) { return den > 0.0 ? num / den : kNaN; }

std::optional<std::size_t> recovery_episodes(const std::vector<double>& returns, std::size_t e, double before,
                                             std::size_t horizon, const SwitchCostConfig& config) {
  const double target = before - config.tolerance * std::fabs(before);
  for (std::size_t k = 1; k <= horizon; ++k) {
    const std::size_t first = e + (k > config.window ? k - config.window + 1 : 1);
    if (episode_mean(returns, first, e + k) >= target) return k;
  }
  return std::nullopt;
}

}  // namespace

RunSwitchCost run_switch_cost(const std::vector<double>& returns, const std::vector<DecisionRow>& decisions,
                              const SwitchCostConfig& config) {
  RunSwitchCost out;
  const std::size_t w = config.window;
  const std::size_t n = returns.size();
  std::vector<unsigned> update_episodes;
  for (const DecisionRow& d : decisions) update_episodes.push_back(d.episode);
  std::sort(update_episodes.begin(), update_episodes.end());

  std::vector<double> befores, afters, recovered;
  for (const DecisionRow& d : decisions) {
    if (!d.switched) continue;
    const std::size_t e = d.episode;
    if (w == 0 || e < w || e + w > n) {
      ++out.excluded;
      continue;
    }
    SwitchCost s;
    s.episode = d.episode;
    s.before = episode_mean(returns, e - w + 1, e);
    s.after = episode_mean(returns, e + 1, e + w);
    s.dip = s.after - s.before;
    s.ratio = positive_ratio(s.after, s.before);
    const auto next = std::upper_bound(update_episodes.begin(), update_episodes.end(), d.episode);
    const std::size_t stop = next == update_episodes.end() ? n : std::min<std::size_t>(*next, n);
    s.recovery = recovery_episodes(returns, e, s.before, stop - e, config);
    if (s.recovery) {
      recovered.push_back(static_cast<double>(*s.recovery));
    } else {
      ++out.never_recovered;
    }
    befores.push_back(s.before);
    afters.push_back(s.after);
    out.switches.push_back(s);
  }
  std::stable_sort(out.switches.begin(), out.switches.end(),
                   [](const SwitchCost& a, const SwitchCost& b) { return a.episode < b.episode; });

  std::vector<double> dips;
  for (const SwitchCost& s : out.switches) dips.push_back(s.dip);
  out.mean_dip = mean_of(dips);
  out.ratio = positive_ratio(mean_of(afters), mean_of(befores));
  std::sort(recovered.begin(), recovered.end());
  out.median_recovery = sorted_quantile(recovered, 0.5);
  return out;
}

}  // namespace nasdqn_app
