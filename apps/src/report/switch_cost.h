// What an architecture switch costs in return: for every switch of one run,
// the mean return just before and just after it, and how many episodes the
// new network needs to get back to where the old one was.
//
// Episodes are 1-based as in the run files: returns[i] is episode i+1, and a
// decision row with episode e ran after episode e, so episodes 1..e were
// played by the old network and e+1.. by the new one.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "report/run_reader.h"

namespace nasdqn_app {

constexpr std::size_t kSwitchWindow = 20;     // episodes on each side of a switch
constexpr double kSwitchTolerance = 0.05;     // recovered = within 5% of |before|

struct SwitchCostConfig {
  std::size_t window = kSwitchWindow;      // W, episodes, >= 1
  double tolerance = kSwitchTolerance;     // fraction of |before|, >= 0
};

// One counted switch at episode e.
struct SwitchCost {
  unsigned episode = 0;     // e
  double before = 0.0;      // mean return of episodes e-W+1..e
  double after = 0.0;       // mean return of episodes e+1..e+W
  double dip = 0.0;         // after - before (negative = the switch cost return)
  double ratio = 0.0;       // after / before; NaN unless before > 0 (see below)
  // The smallest k >= 1 such that the mean of episodes
  // e+max(1, k-W+1)..e+k (the last min(k, W) episodes after the switch,
  // never one before it) is >= before - tolerance*|before|, with k at most
  // the distance to the next architecture update (any decision row, switched
  // or not: from there on the return is the next decision's doing) or to
  // the end of the run. No value when it is never reached.
  std::optional<std::size_t> recovery;
};

// The switches of one run and their aggregates; what a report shows.
struct RunSwitchCost {
  std::vector<SwitchCost> switches;   // counted switches, in episode order
  std::size_t excluded = 0;           // switched rows without two full windows
  double mean_dip = 0.0;              // mean of the dips; NaN without switches
  double ratio = 0.0;                 // mean(after) / mean(before); NaN as for SwitchCost::ratio
  double median_recovery = 0.0;       // over the switches that recovered; NaN if none did
  std::size_t never_recovered = 0;
};

// Every decision row with switched = 1 whose episode e has a full window of
// W episodes before it (e >= W) and after it (e + W <= episodes run) is
// counted; the others are only counted as excluded. A switch in the first
// W episodes has no fair "before"; a switch at or near the final episode
// (the update after the last episode is logged, but no episode ever runs
// on its network) has no "after", and a partial window would compare a
// handful of noisy episodes with twenty.
//
// The ratio is NaN when its denominator is not positive: with before <= 0
// (the pendulum's returns are negative early in training) a worse "after"
// would give a larger ratio. The dip has no such problem and is always set.
// A NaN return in a window makes that switch's means NaN (and it never
// recovers), as NaN returns do for every other metric.
RunSwitchCost run_switch_cost(const std::vector<double>& returns, const std::vector<DecisionRow>& decisions,
                              const SwitchCostConfig& config = SwitchCostConfig{});

}  // namespace nasdqn_app
