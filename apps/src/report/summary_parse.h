// summary.json read back: the metrics parameters it was built with and
// every run's metrics, exactly as assemble_report computed them (the
// "runs" numbers are written with 17 significant digits). So a study's
// report can be rebuilt from each scenario's summary.json alone when its
// runs/ are not there: committed reference summaries, or scenarios run on
// other machines. Pure: text in, metrics out.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/report_summaries.h"
#include "report/return_metrics.h"
#include "common/stats.h"

namespace nasdqn_app {

struct SummaryRuns {
  MetricsConfig metrics;        // from "parameters"
  BootstrapConfig bootstrap;    // resamples and confidence from "parameters"; the seed is the report's
  std::vector<RunMetrics> runs; // in file order
  // "config": the configuration the runs were made with, (name, text) in
  // file order as read_config_params gives config.json's; empty when the
  // file has none.
  std::vector<std::pair<std::string, std::string>> config;
};

// false with *error (the JSON position, or the run and member) and an
// empty *out when the text is not a summary.json this program writes.
bool parse_summary_runs(const std::string& text, SummaryRuns* out, std::string* error);

}  // namespace nasdqn_app
