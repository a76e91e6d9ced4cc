// What a directory's returns are measured against: the optimal,
// zero-torque and random-action mean returns of its pendulum (config.json's
// env.* values; `nasdqn optimal` computes the same), and the threshold of
// "episodes to threshold" that follows from it.
//
// The paper's threshold, 150 on the 50-episode mean, is 75% of the most a
// 200-step episode can earn and 75.03% of the optimal mean return from its
// starts (199.93). It means nothing on another pendulum: from swing-up
// starts the optimum is 51.5, so no agent could ever reach 150. So the
// threshold stays the paper's 150 on the paper's pendulum, and on any other
// it is the same fraction, 75%, of that pendulum's optimal mean return.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

using ConfigParams = std::vector<std::pair<std::string, std::string>>;

// nasdqn optimal's three numbers, on the default DP grid.
struct Yardstick {
  double optimal = 0.0;
  double zero_torque = 0.0;
  double random_action = 0.0;
  bool known = false;  // false when config.json lacks a valid pendulum
};

constexpr double kThresholdFractionOfOptimal = 0.75;

// Whether a run's recorded parameters are a pendulum run's (no "plant" key,
// or plant = pendulum).
bool is_pendulum_run(const ConfigParams& params);

// Solves the DP (about 2.5 s at -O3) for the pendulum of the params; env.*
// values that do not parse leave the default, an invalid pendulum, or a run
// of another plant, gives known = false. The last 8 pendulums' answers are remembered for the life
// of the process (thread-safe), so asking again costs nothing.
Yardstick yardstick_of(const ConfigParams& params);

// How many DP solves yardstick_of has run in this process (the memo's
// misses), for tests.
unsigned long yardstick_solves();

// true when every env.* value of the params is the paper's default (or
// absent): the report then keeps the paper's threshold without a DP solve.
bool is_paper_pendulum(const ConfigParams& params);

// On a Gymnasium plant: sets the threshold to its reward threshold
// (PlantSpec::solved_return: CartPole-v1 475, MountainCar-v0 -110). On a pendulum that is
// not the paper's and a known yardstick: sets the threshold to 75% of its
// optimal return. Either says so in options->threshold_note. Otherwise (the paper's pendulum, an unknown
// yardstick, or an optimum that is not positive, where a fraction of it
// would lie above it) leaves the options as they are.
void adapt_threshold(const ConfigParams& params, const Yardstick& yardstick, ReportOptions* options);

// A return as a percentage of the optimal return (NaN when the yardstick is
// unknown or the value is NaN).
double percent_of_optimal(const Yardstick& y, double value);

}  // namespace nasdqn_app
