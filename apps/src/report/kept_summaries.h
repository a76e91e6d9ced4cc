// The disk side of combining (combine.h): a directory's runs, its
// config.json and the runs its summary.json keeps, assembled into one
// report. Used by `nasdqn report DIR` (so the summary.json it writes holds
// every agent, and a study can later be rebuilt from summaries alone) and
// by the study report for each scenario folder that has runs.
#pragma once

#include <string>
#include <vector>

#include "report/combine.h"
#include "report/report_contents.h"

namespace nasdqn_app {

// assemble_report over `runs` (read from dir/runs/, with `config` from
// dir/config.json) and the runs dir/summary.json keeps. Without a
// summary.json, or one that keeps no run, it is assemble_report as it
// was. A summary.json that keeps runs but is not a summary, was made with
// another configuration or judged with other windows, threshold or
// bootstrap: false with *error, one line naming the file and the
// difference, and *out untouched.
bool assemble_with_kept_summaries(const std::string& dir, std::vector<RunData> runs, ConfigMembers config,
                                  const ReportOptions& options, ReportContents* out, std::string* error);

// The configuration recorded in dir/summary.json ("config"), for a check
// before new runs join a folder that holds only summaries (`nasdqn
// study`). false with *error when the file cannot be read or parsed.
bool read_summary_config(const std::string& dir, ConfigMembers* config, std::string* error);

// The report of dir/summary.json alone, for a folder whose run files are
// not kept (a study's scenario, the committed reference run): the per-run
// metrics as its report computed them, judged with the windows and the
// bootstrap it was built with, and shown with the configuration it
// records (`params`, from config.json, where it records none). That
// threshold must be the one `options` has (the yardstick rule today), or a
// report would mix two definitions of episodes to threshold. false with
// *error naming the file otherwise.
bool report_from_summary_json(const std::string& dir, ConfigMembers params, ReportOptions options, ReportContents* out,
                              std::string* error);

// Whether dir/runs/ holds any file (an empty or absent runs/ holds none);
// false with *error when runs/ exists but cannot be listed.
bool run_files_present(const std::string& dir, bool* any, std::string* error);

}  // namespace nasdqn_app
