// Reads the run files described in run_files.h back into memory for the
// report. Lenient by design: a run that is still being written (a torn last
// line, no run.json yet) or that lost a file is reported with what is there,
// and every skipped line becomes a warning instead of an error.
//
// Columns are found by their header name, not by position, so adding a
// column to a format in run_files.h does not break old reports.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace nasdqn_app {

// One row of <agent>-seed<K>-decisions.csv, the fields the report uses.
struct DecisionRow {
  unsigned update = 0;
  unsigned episode = 0;      // the update ran after this episode
  std::string previous;      // architecture names, e.g. 3x64-relu
  std::string chosen;
  bool explored = false;
  bool switched = false;
  // The transfer of a switch (files written before the transfer modes have
  // no such columns: overlap, NaN drifts, 0 steps).
  std::string transfer_mode = "overlap";
  bool transfer_exact = false;
  double q_drift_max = std::numeric_limits<double>::quiet_NaN();
  double q_drift_rel_rmse = std::numeric_limits<double>::quiet_NaN();
  double greedy_agreement = std::numeric_limits<double>::quiet_NaN();
  unsigned distill_steps = 0;
  double q_drift_rel_rmse_after = std::numeric_limits<double>::quiet_NaN();
  double greedy_agreement_after = std::numeric_limits<double>::quiet_NaN();
  bool refused = false;
};

// <agent>-seed<K>-run.json; NaN for every number the file does not have.
struct RunSummaryFile {
  static constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
  double episodes_planned = kMissing;
  double episodes_done = kMissing;
  double train_seconds = kMissing;
  double switch_seconds = kMissing;
  double switches = kMissing;
  double greedy_mean = kMissing;  // final policy's greedy evaluation (finished runs)
  double greedy_std = kMissing;
  bool final_switch = false;               // the update after the last episode switched
  double greedy_mean_post_update = kMissing;  // that update's network (final_switch only)
  bool finished = false;
  bool has_finished = false;
};

struct RunData {
  std::string agent;
  unsigned seed = 0;
  bool has_episodes = false;    // the episodes CSV exists and was readable
  bool has_decisions = false;
  bool has_run_json = false;
  std::vector<double> returns;          // per episode, file order
  std::vector<std::string> arch;        // per episode, e.g. "3x64-relu" ("" if unknown)
  std::vector<DecisionRow> decisions;
  RunSummaryFile summary;
  std::vector<std::string> warnings;    // "nas-seed1.csv line 7: ..." for skipped input
};

// Splits "nas-seed12.csv", "nas-seed12-decisions.csv" or
// "nas-seed12-run.json" into agent and seed. The agent is everything before
// the LAST "-seed", so agent names may themselves contain '-'.
enum class RunFileKind { kEpisodes, kDecisions, kRunJson };
bool parse_run_file_name(const std::string& file_name, std::string* agent, unsigned* seed,
                         RunFileKind* kind);

// "2x32-relu" from the CSV's layers, units and activation columns
// (relu|tanh|leaky_relu; leaky_relu is shortened to lrelu as in arch_name).
std::string run_arch_name(const std::string& layers, const std::string& units,
                          const std::string& activation);

// Every run under dir/runs/ that has at least one of its three files, in
// (agent, seed) order by plain string/number comparison. Returns false only
// when dir/runs/ cannot be listed.
bool read_runs(const std::string& dir, std::vector<RunData>* runs, std::string* error);

// One run's three files (missing files leave has_* false).
RunData read_run(const std::string& dir, const std::string& agent, unsigned seed);

// The members of dir/config.json as (name, text) in file order. Returns
// false with *error when the file exists but is not a JSON object; a
// missing file is not an error (*params stays empty).
bool read_config_params(const std::string& dir, std::vector<std::pair<std::string, std::string>>* params,
                        std::string* error);

}  // namespace nasdqn_app
