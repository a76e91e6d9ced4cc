// What the report of a study (nasdqn study) shows, assembled once
// from its scenario directories: each scenario's own report contents, the
// pendulum's optimal, zero-torque and random-action returns for that
// scenario as the yardstick, the agent pairs that matter, and the paper's
// claims judged per scenario and per transfer mode.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"
#include "report/yardstick.h"

namespace nasdqn_app {

// P(A's final mean > B's) over all (run of A, run of B) pairs, and the
// same for the greedy mean of the deployed policy.
struct PairComparison {
  std::string a, b;
  double p = 0.0;  // NaN when either has no run
  double ci_lo = 0.0, ci_hi = 0.0;  // stratified bootstrap (stats.h); NaN when either has no run
  std::size_t runs_a = 0, runs_b = 0;
  double p_greedy = 0.0;  // as p, on the greedy means
  double greedy_ci_lo = 0.0, greedy_ci_hi = 0.0;
  std::size_t greedy_runs_a = 0, greedy_runs_b = 0;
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
  // The scenario's own report, relative to its directory, that the study
  // links to: report.html, or summary.md where only the summaries are kept
  // (a committed reference study has no report.html).
  std::string full_report = "report.html";
};

struct StudyContents {
  std::vector<ScenarioResult> scenarios;
};

// One scenario's part of the study from its report contents (from its runs
// or its summary.json; study.h reads them) and its yardstick; pure, so the
// fuzz target and the tests can call it without a disk or a DP solve.
ScenarioResult scenario_result_of(const std::string& name, ReportContents report, const Yardstick& yardstick);

}  // namespace nasdqn_app
