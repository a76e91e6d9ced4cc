// What a race run (and a grow run) records about the networks it chose
// among, read back for the report: the final candidates with both their
// evaluations (run.json's kept_* lists, run_files.h), and for a race the
// story of its evaluations (the race columns of decisions.csv).
//
// The report asks three things of them:
//   - Did the race deploy the best of its final candidates? Its final
//     evaluation (30 episodes from the race's own start states) ranks
//     them; the report's evaluation (100 other states) may rank them
//     otherwise, and how often and by how much says whether 30 episodes
//     are enough.
//   - What would a cheaper choice among the same candidates have cost in
//     return? Two rules, applied afterwards to the final candidates:
//     deploy.smallest_within (nasdqn/deploy.h), and a cost-weighted score
//     eval - w x MACs / 1000 with w set per run by a fixed rule
//     (cost_weight_rule below). Neither changes the run: in-run promotion
//     used the run's own select.cost_weight.
//   - How far does a challenger that only watched lag the network that
//     acts (the "tandem" effect)? At every evaluation after the first, the
//     incumbent that acted through the interval against the best challenger
//     beside it, which learned from the same minibatches without acting.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace nasdqn_app {

// One network a run kept (run.json's kept_* lists), smallest first.
struct KeptNetwork {
  std::string arch;         // "3x64-relu"
  double macs = 0.0;        // nasdqn::arch_macs of it
  double train_eval = 0.0;  // the trainer's own evaluation, which ranked it
  double greedy_mean = std::numeric_limits<double>::quiet_NaN();  // the report's evaluation
};

struct KeptNetworks {
  std::vector<KeptNetwork> networks;
  // The random policy's return from the trainer's evaluation start states
  // (the reference of deploy.smallest_within); NaN when not recorded.
  double random_return = std::numeric_limits<double>::quiet_NaN();
};

// The race columns of one decisions row (race_check rows only).
struct RaceCheckRow {
  unsigned episode = 0;
  std::string incumbent;  // acted through the interval before the check
  std::string chosen;     // acts after it
  std::vector<std::string> candidates;  // evaluated, slot order
  std::vector<double> evals;            // their evaluation means
};

// A race run's evaluations summed up; NaN where there is nothing to sum.
struct RaceRunStats {
  bool present = false;             // the run has race checks
  std::size_t checks = 0;
  std::size_t promotions = 0;       // checks whose winner was a challenger
  // Mean over the checks after the first of incumbent eval - best
  // challenger eval (positive: the one that acted is ahead).
  double tandem_gap = std::numeric_limits<double>::quiet_NaN();
  std::size_t gap_checks = 0;
};

RaceRunStats race_run_stats(const std::vector<RaceCheckRow>& rows);

// The choices among a run's final candidates; -1 when there are none.
int kept_index_of(const KeptNetworks& kept, const std::string& arch);
int kept_best_on_report(const KeptNetworks& kept);
// deploy.smallest_within = x_percent of (best train_eval - random return).
int kept_smallest_within(const KeptNetworks& kept, double x_percent);
// The per-run cost weight of the cost-weighted rule: the weight at which
// the best-evaluated candidate's whole cost is worth `share` of the return
// range from random to it, w = share x (best - random) / (its MACs / 1000).
double cost_weight_rule(const KeptNetworks& kept, double share);
// argmax train_eval - w x macs / 1000 (ties: fewer MACs, the earlier).
int kept_cost_weighted(const KeptNetworks& kept, double cost_weight);

}  // namespace nasdqn_app
