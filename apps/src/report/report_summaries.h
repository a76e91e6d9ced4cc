// What the report says about each run and each agent, computed once and
// then written out as CSV, Markdown, JSON, SVG and HTML, so the five outputs
// can never disagree about a number.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/return_metrics.h"
#include "report/run_reader.h"
#include "common/stats.h"

namespace nasdqn_app {

// Which of a run's three files were read (run_reader.h); summary.json
// records them, so a run known only from a summary says the same.
struct RunFiles {
  bool episodes = false;
  bool decisions = false;
  bool run_json = false;
};

// One row of summary.csv. NaN where the run has no value (no episodes, no
// run.json).
struct RunMetrics {
  std::string agent;
  unsigned seed = 0;
  std::size_t episodes = 0;
  std::size_t final_count = 0;   // episodes in the final window
  double final_mean = 0.0;
  double final_std = 0.0;        // population std over the final window
  double peak = 0.0;
  std::optional<std::size_t> episodes_to_threshold;
  double train_seconds = 0.0;
  double switch_seconds = 0.0;
  std::size_t updates = 0;       // rows of the decisions file
  std::size_t switches = 0;      // of which switched
  double greedy_mean = 0.0;      // final policy, greedy, from run.json (NaN if absent)
  double greedy_std = 0.0;
  bool has_switch_cost = false;  // both an episodes and a decisions file were read
  RunSwitchCost switch_cost;     // empty unless has_switch_cost
  RunFiles files;
  // The deployed network (deployed_network.h): "" and NaN when unknown.
  std::string deployed_arch;
  double deployed_macs = std::numeric_limits<double>::quiet_NaN();
  // grow and race: the networks the run kept; race: its evaluations
  // (race_record.h).
  KeptNetworks kept;
  RaceRunStats race;
  // Stopped by divergence in this episode (1-based; 0 when the run.json
  // says so but not where); NaN for a run that did not diverge. Its
  // metrics cover the episodes before.
  double diverged_episode = std::numeric_limits<double>::quiet_NaN();
};

RunMetrics compute_run_metrics(const RunData& run, const MetricsConfig& config);

// One metric of one agent across its runs (seeds).
struct MetricSummary {
  std::size_t n = 0;             // runs with a value
  double mean = 0.0;
  double std = 0.0;              // SAMPLE std across runs (n-1); NaN for n < 2
  double ci_lo = 0.0;            // 95% percentile-bootstrap CI of the mean;
  double ci_hi = 0.0;            // NaN for n < 2 (one run says nothing about spread)
  double iqm = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::vector<double> values;    // the finite per-run values, in seed order
};

// NaN values are dropped first; `config.seed` is used as given.
MetricSummary summarise_metric(const std::vector<double>& values, const BootstrapConfig& config);

struct AgentSummary {
  std::string agent;
  std::string label;
  std::string colour;
  std::vector<unsigned> seeds;         // every run of the agent
  std::size_t runs_with_episodes = 0;
  MetricSummary final_mean;
  MetricSummary final_std;
  MetricSummary peak;
  MetricSummary episodes_to_threshold; // over the runs that reached it only
  std::size_t reached = 0;             // runs that reached the threshold
  MetricSummary train_seconds;
  MetricSummary switch_seconds;
  MetricSummary switch_fraction;       // switch_seconds / train_seconds per run that has both
  MetricSummary greedy_mean;           // greedy evaluation of each run's final policy
  // The cost of a switch (switch_cost.h), one value per run with
  // has_switch_cost: switches counted, mean dip, mean(after)/mean(before),
  // median recovery episodes and never-recovered count. Except for the
  // count, a run with no counted switch has no value (NaN, dropped).
  MetricSummary switches_counted;
  MetricSummary switch_dip;
  MetricSummary switch_ratio;
  MetricSummary switch_recovery;
  MetricSummary switch_never_recovered;
  std::vector<double> switch_dips;     // every counted switch's dip, seed then episode order
  // Episodes-to-threshold with the runs that never reached it counted at
  // (episodes run + 1): a lower bound on when they would have, so means of
  // these are bounds, flagged by `censored` (used by claim (b)).
  std::vector<double> ett_censored;
  std::size_t censored = 0;
  double p_nas_beats = 0.0;            // P(nas final_mean > this agent's); NaN for nas or no data
  // The deployed networks: their multiply-accumulates per action over the
  // runs whose shape is known, and each shape seen with its number of runs
  // (most runs first, then the cheaper shape).
  MetricSummary deployed_macs;
  std::vector<std::pair<std::string, std::size_t>> deployed_shapes;
};

// Per-agent summaries in report order (ordered_agents). Each metric's
// bootstrap uses its own seed, bootstrap.seed ^ label_hash("agent/metric"),
// so adding an agent or a metric changes no other interval.
std::vector<AgentSummary> summarise_agents(const std::vector<RunMetrics>& runs,
                                           const BootstrapConfig& bootstrap);

const AgentSummary* find_agent(const std::vector<AgentSummary>& agents, const std::string& name);

}  // namespace nasdqn_app
