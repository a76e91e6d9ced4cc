// What the report of a study (nasdqn study, issue #13) shows, assembled once
// from its scenario directories: each scenario's own report contents, the
// pendulum's optimal, zero-torque and random-action returns for that
// scenario as the yardstick, the agent pairs that matter, and the paper's
// claims judged per scenario and per transfer mode.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

// nasdqn optimal's three numbers for a scenario's pendulum (config.json's
// env.* values), on the default DP grid.
struct Yardstick {
  double optimal = 0.0;
  double zero_torque = 0.0;
  double random_action = 0.0;
  bool known = false;  // false when config.json lacks a valid pendulum
};

// P(A's final mean > B's) over all (run of A, run of B) pairs.
struct PairComparison {
  std::string a, b;
  double p = 0.0;  // NaN when either has no run
  std::size_t runs_a = 0, runs_b = 0;
};

// The paper's claims with one agent pair standing for NAS-DQN and
// Random-NAS: the paper's (nas, random) or the switches that keep what was
// learned (nas-fp, random-fp).
struct ClaimSet {
  std::string transfer;  // "overlap (the paper's)" or "preserve+distill"
  std::string nas, random;
  std::vector<ClaimResult> claims;
};

struct ScenarioResult {
  std::string name;  // the directory name under the study, e.g. "balance"
  ReportContents report;
  Yardstick yardstick;
  std::vector<PairComparison> pairs;
  std::vector<ClaimSet> claim_sets;
};

struct StudyContents {
  std::vector<ScenarioResult> scenarios;
};

// Reads DIR/<scenario>/ for each name. false with *error when a scenario's
// runs cannot be read or it has none.
bool assemble_study(const std::string& dir, const std::vector<std::string>& scenarios, const ReportOptions& options,
                    StudyContents* out, std::string* error);

// A return as a percentage of the scenario's optimal return (NaN when the
// yardstick is unknown or the value is NaN).
double percent_of_optimal(const Yardstick& y, double value);

}  // namespace nasdqn_app
