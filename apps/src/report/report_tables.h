// summary.csv (one row per run, for other tools) and summary.md (the same
// numbers for people: per-agent tables, P(beat), the claim verdicts).
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

constexpr const char* kSummaryCsvHeader =
    "agent,seed,final_mean,final_std,peak,episodes_to_threshold,train_seconds,switch_seconds,greedy_mean,"
    "switches_counted,switch_dip_mean,switch_ratio,switch_recovery_median,switch_never_recovered,diverged_episode";

std::string summary_csv(const ReportContents& report);

std::string summary_markdown(const ReportContents& report);

// The cells shared by summary.md and report.html, as plain text (the
// caller escapes): header and one row per agent for one metric.
// A Markdown table (first column left-aligned, the others right-aligned).
std::string md_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// "162.1 [146, 177.8]": a mean and its 95% CI, or "n/a" without runs.
std::string mean_ci_text(const MetricSummary& m);

// The report's first table: one row per agent with the numbers a reader
// looks for first (final mean, its IQM, the deployed policy's greedy mean,
// episodes to threshold), each mean with its 95% bootstrap CI.
std::vector<std::string> headline_header();
std::vector<std::vector<std::string>> headline_rows(const ReportContents& report);

std::vector<std::string> metric_table_header();
std::vector<std::vector<std::string>> metric_table_rows(const ReportContents& report, const MetricColumn& metric);

// Per-run table: header and rows (all runs, report order).
std::vector<std::string> run_table_header();
std::vector<std::vector<std::string>> run_table_rows(const ReportContents& report);

// "Cost of a switch": one row per agent (switch_cost.h), "n/a" where an
// agent has no decisions file or no counted switch.
std::vector<std::string> switch_cost_table_header();
std::vector<std::vector<std::string>> switch_cost_table_rows(const ReportContents& report);

// "agent | P(NAS-DQN beats agent)" rows for every agent but nas.
std::vector<std::vector<std::string>> p_beat_rows(const ReportContents& report);

}  // namespace nasdqn_app
