#include "report/report.h"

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
  if (error != nullptr) *error = why;
  return false;
}

}  // namespace

bool build_report(const std::string& dir, std::string* error) { return build_report(dir, ReportOptions{}, error); }

bool build_report(const std::string& dir, const ReportOptions& options, std::string* error) {
  std::vector<RunData> runs;
  if (!read_runs(dir, &runs, error)) return false;
  if (runs.empty()) {
    if (error != nullptr) {
      *error = "no runs in " + dir + "/runs/ (expected files named <agent>-seed<K>.csv, -decisions.csv or -run.json)";
    }
    return false;
  }
  std::vector<std::pair<std::string, std::string>> params;
  std::string config_error;
  std::vector<std::string> config_warnings;
  const bool config_ok = read_config_params(dir, &params, &config_error, &config_warnings);

  // A DP solve only for a pendulum that is not the paper's: its threshold
  // follows from its optimal return (yardstick.h).
  ReportOptions adapted = options;
  if (config_ok && !is_paper_pendulum(params)) adapt_threshold(params, yardstick_of(params), &adapted);
  // With the runs a summary.json beside them keeps (combine.h), so the
  // summary.json written below holds every agent.
  ReportContents report;
  std::string combine_error;
  if (!assemble_with_kept_summaries(dir, std::move(runs), std::move(params), adapted, &report, &combine_error)) {
    if (error != nullptr) *error = combine_error;
    return false;
  }
  // config.json's warnings first: they concern every run.
  if (!config_ok) config_warnings.insert(config_warnings.begin(), config_error + "; parameters not shown");
  report.warnings.insert(report.warnings.begin(), config_warnings.begin(), config_warnings.end());
  const std::vector<Figure> figures = build_figures(report);

  // Joined as std::filesystem's operator/ would (no doubled separator).
  const std::string root = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  std::string why;
  if (!nasdqn_host::make_dirs(root + "figures", &why)) {
    if (error != nullptr) *error = why;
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
