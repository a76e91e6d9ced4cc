// Everything one report shows, assembled once from the run files: the runs,
// their metrics, the per-agent summaries, the claim verdicts, the run's
// parameters and the warnings. Every writer (CSV, Markdown, JSON, figures,
// HTML) reads only this.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/report_claims.h"
#include "report/report_summaries.h"
#include "report/run_reader.h"

namespace nasdqn_app {

struct ReportOptions {
  MetricsConfig metrics;
  BootstrapConfig bootstrap;
  ClaimRules claims;
  // Why metrics.threshold is not the paper's 150 (yardstick.h), shown with
  // the method notes; empty when it is.
  std::string threshold_note;
  // The Gymnasium environment the runs' plant follows ("" for the
  // pendulum and for a plant outside the library): its published DQN
  // results stand beside the greedy means (published_results.h).
  std::string gymnasium_id;
};

struct ReportContents {
  ReportOptions options;
  std::vector<RunData> runs;             // the runs read from files; agent order, then seed
  // Every run's metrics, agent order then seed: those of `runs` and, in a
  // combined report (combine.h), the runs kept from a summary.json, which
  // have no RunData. Equal to `runs` one for one otherwise.
  std::vector<RunMetrics> run_metrics;
  std::vector<AgentSummary> agents;      // agent order
  std::vector<ClaimResult> claims;
  std::vector<std::pair<std::string, std::string>> params;   // config.json, file order
  std::vector<std::string> warnings;     // skipped lines, missing files, unfinished runs
};

ReportContents assemble_report(std::vector<RunData> runs,
                               std::vector<std::pair<std::string, std::string>> params,
                               const ReportOptions& options);

// The same with runs known only by their metrics beside them (the kept
// runs of an earlier summary.json, combine.h): one report over both, every
// run in agent order, then seed; `runs` keeps only the runs with files.
ReportContents assemble_report(std::vector<RunData> runs, std::vector<RunMetrics> kept,
                               std::vector<std::pair<std::string, std::string>> params,
                               const ReportOptions& options);

// The same from runs known only by their metrics (a summary.json read back,
// summary_parse.h): `runs` stays empty, so there are no learning curves and
// no run-file warnings; the per-agent summaries and the claims are
// computed as assemble_report computes them.
ReportContents report_from_metrics(std::vector<RunMetrics> metrics,
                                   std::vector<std::pair<std::string, std::string>> params,
                                   const ReportOptions& options);

// The per-agent metrics in table order, with what each one means.
struct MetricColumn {
  const char* key;          // summary.csv / summary.json name
  std::string title;        // one line, with the unit
  MetricSummary AgentSummary::*member;
};
std::vector<MetricColumn> summary_metrics(const ReportOptions& options);

// One sentence per statistical convention the report uses (which std,
// which CI, IQM weights, never-reached runs), for every output that shows
// numbers.
std::vector<std::string> method_notes(const ReportOptions& options);

// How the "Cost of a switch" numbers are defined, with the configured
// window and tolerance; shown beside that table and in summary.json.
std::string switch_cost_note(const ReportOptions& options);

}  // namespace nasdqn_app
