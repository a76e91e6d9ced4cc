// Per-run metrics of the paper's protocol (section "Experimental Protocol
// and Baselines"), computed from one run's episode returns in episode order.
//
// The windows and the threshold are parameters so a shorter smoke run can be
// judged by the same code; the defaults are the paper's values.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "report/switch_cost.h"

namespace nasdqn_app {

constexpr std::size_t kFinalWindow = 100;    // "the final 100 episodes"
constexpr std::size_t kRollingWindow = 50;   // "the 50-episode rolling average"
constexpr double kReturnThreshold = 150.0;   // "first exceed a threshold of 150"

struct MetricsConfig {
  std::size_t final_window = kFinalWindow;
  std::size_t rolling_window = kRollingWindow;
  double threshold = kReturnThreshold;
  SwitchCostConfig switch_cost;   // windows around each architecture switch
};

struct FinalReturnStats {
  double mean = 0.0;       // mean return over the window; NaN without episodes
  double std = 0.0;        // POPULATION std over the window (the paper's stability)
  std::size_t count = 0;   // episodes in the window: min(window, episodes)
};

// Mean and population standard deviation of the last `window` returns, or
// of all of them when the run is shorter.
FinalReturnStats final_return_stats(const std::vector<double>& returns,
                                    std::size_t window = kFinalWindow);

// Largest single-episode return; NaN without episodes or when any return
// is NaN.
double peak_return(const std::vector<double>& returns);

// The first episode e (1-based) whose full trailing window e-window+1..e has
// a mean strictly above `threshold`. No value when it never happens,
// including runs shorter than the window (a partial window is not a rolling
// average of `window` episodes).
std::optional<std::size_t> episodes_to_threshold(const std::vector<double>& returns,
                                                 std::size_t window = kRollingWindow,
                                                 double threshold = kReturnThreshold);

// Trailing rolling mean, one value per episode. The first window-1 values
// average the episodes seen so far, so a learning curve starts at episode 1;
// from episode `window` on each value is the full-window mean used by
// episodes_to_threshold. Each window is summed afresh (not by a running
// difference) so no rounding drifts in over a long run.
std::vector<double> rolling_mean(const std::vector<double>& returns,
                                 std::size_t window = kRollingWindow);

// How often each name in `names` occurs in `per_episode`, in `names` order;
// names not in the list are not counted.
std::vector<std::size_t> count_names(const std::vector<std::string>& per_episode,
                                     const std::vector<std::string>& names);

}  // namespace nasdqn_app
