#include "report/report.h"

#include "common/path_join.h"
#include "host/host.h"
#include "report/report_figures.h"
#include "report/report_html.h"
#include "report/report_json.h"
#include "report/kept_summaries.h"
#include "report/report_tables.h"
#include "report/run_reader.h"
#include "report/yardstick.h"

namespace nasdqn_app {
namespace {

// Atomically (host.h): a reader of DIR never sees half a report, and a
// crash while rewriting keeps the previous one.
bool write_file(const std::string& path, const std::string& text, std::string* error) {
  std::string why;
  if (nasdqn_host::write_file_atomic(path, text, &why)) return true;
  *error = why;
  return false;
}

}  // namespace

bool build_report(const std::string& dir, std::string* error) { return build_report(dir, ReportOptions{}, error); }

bool build_report(const std::string& dir, const ReportOptions& options, std::string* error) {
  std::string local_error;
  if (error == nullptr) error = &local_error;
  // A folder of summaries alone (its run files not kept, as in the
  // committed reference runs) is reported from its summary.json.
  bool run_files = false;
  if (!run_files_present(dir, &run_files, error)) return false;
  const bool from_summary = !run_files && nasdqn_host::path_exists(joined_path(dir, "summary.json"));
  std::vector<RunData> runs;
  if (!from_summary) {
    if (!read_runs(dir, &runs, error)) return false;
    if (runs.empty()) {
      *error = "no runs in " + dir + "/runs/ (expected files named <agent>-seed<K>.csv, -decisions.csv or -run.json)";
      return false;
    }
  }
  std::vector<std::pair<std::string, std::string>> params;
  std::string config_error;
  std::vector<std::string> config_warnings;
  const bool config_ok = read_config_params(dir, &params, &config_error, &config_warnings);

  // A DP solve only for a pendulum that is not the paper's: its threshold
  // follows from its optimal return (yardstick.h).
  ReportOptions adapted = options;
  if (config_ok && !is_paper_pendulum(params)) adapt_threshold(params, yardstick_of(params), &adapted);
  // Runs join the runs a summary.json beside them keeps (combine.h), so
  // the summary.json written below holds every agent.
  ReportContents report;
  const bool assembled =
      from_summary ? report_from_summary_json(dir, std::move(params), adapted, &report, error)
                   : assemble_with_kept_summaries(dir, std::move(runs), std::move(params), adapted, &report, error);
  if (!assembled) return false;
  // A report of summaries alone shows the configuration recorded in them.
  const bool params_shown = config_ok || (from_summary && !report.params.empty());
  // config.json's warnings first: they concern every run.
  if (!config_ok) {
    config_warnings.insert(config_warnings.begin(), config_error + (params_shown ? "" : "; parameters not shown"));
  }
  report.warnings.insert(report.warnings.begin(), config_warnings.begin(), config_warnings.end());
  const std::vector<Figure> figures = build_figures(report);

  const std::string root = joined_path(dir, "");
  std::string why;
  if (!nasdqn_host::make_dirs(root + "figures", &why)) {
    *error = why;
    return false;
  }
  if (!write_file(root + "summary.csv", summary_csv(report), error)) return false;
  if (!write_file(root + "summary.md", summary_markdown(report), error)) return false;
  if (!write_file(root + "summary.json", summary_json(report), error)) return false;
  for (const Figure& f : figures) {
    if (!write_file(root + "figures/" + f.file_name, f.svg, error)) return false;
  }
  return write_file(root + "report.html", report_html(report, figures), error);
}

}  // namespace nasdqn_app
