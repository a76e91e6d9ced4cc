// Reads the run files described in run_files.h back into memory for the
// report. Lenient by design: a run that is still being written (a torn last
// line, no run.json yet) or that lost a file is reported with what is there,
// and every problem becomes a warning naming the file and the line instead
// of an error. What is read is never a guess, though:
//
// - A last line without its '\n' is a torn write (the run was killed
//   mid-line, or is still writing): it is never read as data ("line N:
//   incomplete last line (no newline); ignored").
// - The CSVs are read up to their first malformed row and no further (a
//   wrong field count, a bad number, an episode or update out of sequence,
//   an impossible architecture, flag or transfer mode): skipping a row in
//   the middle would shift every later episode and give a silently wrong
//   report, so the warning names the row and how many later lines were
//   ignored. Episodes must be 1, 2, 3, ...; updates 1, 2, 3, ... at
//   increasing episodes, each starting from the network the previous one
//   left. Blank lines carry nothing and are passed over; non-finite returns
//   are kept (see parse_episodes_text).
// - Every column the report uses is checked; the others are not read.
// - run.json and config.json are written atomically, so a damaged one is a
//   parse error, which names the line and column. Members of the wrong
//   type, negative or fractional counts and out-of-range numbers are
//   ignored with a warning naming the member; values that contradict each
//   other (more episodes done than planned, finished with episodes left,
//   more switch time than training time) are kept and warned about. A
//   run.json whose agent or seed is not its file name's is ignored (it
//   holds another run's numbers). A member named twice: the first counts.
// - check_run_consistency compares the files of one run with each other.
//
// Columns are found by their header name, not by position, so adding a
// column to a format in run_files.h does not break old reports.
//
// The parse_* functions work on text only (no file access), so the fuzz
// target (tests/fuzz/run_dir_target.cpp) runs exactly what the report runs.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "report/race_record.h"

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
  // A race's evaluation (race_check 1; files without the race columns: 0).
  bool race_check = false;
  std::vector<std::string> candidates;  // slot order
  std::vector<double> candidate_evals;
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
  // The deployed network (deployed_network.h): its shape, "" when run.json
  // does not name it, and its multiply-accumulates per action.
  std::string deployed_arch;
  double deployed_macs = kMissing;
  bool finished = false;
  bool has_finished = false;
  // grow and race: the networks the run kept (empty when it lists none).
  KeptNetworks kept;
  // A run stopped by divergence: the episode (1-based) and what went
  // non-finite; NaN and "" otherwise.
  double diverged_episode = kMissing;
  std::string diverged_what;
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
  std::vector<std::string> warnings;    // "nas-seed1.csv line 7: ..." for ignored input
  // "read failed on PATH: reason" when one of the files exists but could
  // not be read (not when it is missing): what is here is then incomplete.
  std::string read_error;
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

// --- the pure parsers: one file's text each ----------------------------------
// `file_name` is the name the warnings use ("nas-seed1.csv"). Each fills
// the fields of its file in *run (which must still hold their defaults) and
// appends its warnings to run->warnings.

// The episodes CSV: returns and arch, has_episodes when the header has the
// 'episode' and 'return' columns. A return that is NaN or infinite is kept,
// not dropped: dropping it would shift every later episode, and a diverged
// run's metrics then come out as NaN (empty) rather than as a flattering
// number computed around the hole.
void parse_episodes_text(const std::string& text, const std::string& file_name, RunData* run);

// The decisions CSV: decisions, has_decisions when the header has the
// 'update' and 'episode' columns.
void parse_decisions_text(const std::string& text, const std::string& file_name, RunData* run);

// run.json: summary, has_run_json when the text is a JSON object. Its
// "agent" and "seed" are checked against run->agent and run->seed.
void parse_run_json_text(const std::string& text, const std::string& file_name, RunData* run);

// config.json's members as (name, text) in file order (a name that appears
// twice is kept once, the first, as a warning says). False with *error
// when the text is not a JSON object; non-fatal problems are appended to
// *warnings when it is not null.
bool parse_config_text(const std::string& text, const std::string& file_name,
                       std::vector<std::pair<std::string, std::string>>* params, std::vector<std::string>* warnings,
                       std::string* error);

// The files of one run against each other, once all three are parsed:
// decisions after the last episode, an episode played by another network
// than the decisions say, run.json's switch count against the decisions.
// Warnings only ("nas-seed1: ..."); nothing is dropped.
void check_run_consistency(RunData* run);

// --- the readers: files through nasdqn_host::read_file, then the parsers ----

// Every run under dir/runs/ that has at least one of its three files, in
// (agent, seed) order by plain string/number comparison. Returns false
// when dir/runs/ cannot be listed or a run file there cannot be read
// (RunData::read_error), with *error saying which.
bool read_runs(const std::string& dir, std::vector<RunData>* runs, std::string* error);

// One run's three files (missing files leave has_* false; one that cannot
// be read is a warning with the reason), checked against each other.
RunData read_run(const std::string& dir, const std::string& agent, unsigned seed);

// The members of dir/config.json (parse_config_text). Returns false with
// *error when the file exists but cannot be read or is not a JSON object;
// a missing file is not an error (*params stays empty).
bool read_config_params(const std::string& dir, std::vector<std::pair<std::string, std::string>>* params,
                        std::string* error, std::vector<std::string>* warnings = nullptr);

}  // namespace nasdqn_app
