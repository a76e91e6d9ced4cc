#include "report.h"

#include <filesystem>
#include <fstream>

#include "report_figures.h"
#include "report_html.h"
#include "report_json.h"
#include "report_tables.h"
#include "run_reader.h"

namespace nasdqn_app {
namespace {

bool write_file(const std::filesystem::path& path, const std::string& text, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    if (error != nullptr) *error = "cannot write " + path.string();
    return false;
  }
  return true;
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
  const bool config_ok = read_config_params(dir, &params, &config_error);

  ReportContents report = assemble_report(std::move(runs), std::move(params), options);
  if (!config_ok) report.warnings.insert(report.warnings.begin(), config_error + "; parameters not shown");
  const std::vector<Figure> figures = build_figures(report);

  namespace fs = std::filesystem;
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root / "figures", ec);
  if (ec) {
    if (error != nullptr) *error = "cannot create " + (root / "figures").string() + ": " + ec.message();
    return false;
  }
  if (!write_file(root / "summary.csv", summary_csv(report), error)) return false;
  if (!write_file(root / "summary.md", summary_markdown(report), error)) return false;
  if (!write_file(root / "summary.json", summary_json(report), error)) return false;
  for (const Figure& f : figures) {
    if (!write_file(root / "figures" / f.file_name, f.svg, error)) return false;
  }
  return write_file(root / "report.html", report_html(report, figures), error);
}

}  // namespace nasdqn_app
