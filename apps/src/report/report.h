// The report side of the host app: reads DIR/runs/ (and DIR/config.json if
// present) and writes DIR/summary.csv, DIR/summary.md, DIR/summary.json,
// DIR/figures/*.svg and DIR/report.html.
//
// Runs that are incomplete (missing decisions or run.json, a torn last line)
// are reported with what is there and listed under "Warnings". The outputs
// depend only on the run files, so building the report twice gives the same
// bytes.
#pragma once

#include <string>

#include "report/report_contents.h"

namespace nasdqn_app {

// With the paper's protocol: final window 100, rolling window 50, threshold
// 150, 10,000 bootstrap resamples, 95% intervals. false with *error when
// DIR/runs/ cannot be read, holds no run files, or an output cannot be
// written.
bool build_report(const std::string& dir, std::string* error);

bool build_report(const std::string& dir, const ReportOptions& options, std::string* error);

}  // namespace nasdqn_app
