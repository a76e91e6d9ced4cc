#include "report/study.h"

#include <cmath>
#include <utility>

#include "host/host.h"
#include "report/kept_summaries.h"
#include "report/report_format.h"
#include "report/run_reader.h"
#include "report/study_contents.h"
#include "report/study_report.h"
#include "report/summary_parse.h"
#include "report/yardstick.h"

namespace nasdqn_app {
namespace {

bool read_scenario(const std::string& dir, const std::string& name, ScenarioResult* out, std::string* error) {
  const std::string scenario_dir = dir + "/" + name;
  ConfigParams params;
  std::string config_error;
  if (!read_config_params(scenario_dir, &params, &config_error)) {
    *error = scenario_dir + "/" + config_error;
    return false;
  }
  const Yardstick yardstick = yardstick_of(params);
  ReportOptions options;
  adapt_threshold(params, yardstick, &options);
  ReportContents report;
  bool runs_here = false;
  if (!run_files_present(scenario_dir, &runs_here, error)) return false;
  if (runs_here) {
    std::vector<RunData> runs;
    if (!read_runs(scenario_dir, &runs, error)) return false;
    if (runs.empty()) {
      *error = "no runs in " + scenario_dir + "/runs/";
      return false;
    }
    // New agents' runs join the agents the summary.json beside them keeps.
    if (!assemble_with_kept_summaries(scenario_dir, std::move(runs), std::move(params), options, &report, error)) {
      return false;
    }
  } else if (!report_from_summary_json(scenario_dir, std::move(params), options, &report, error)) {
    return false;
  }
  *out = scenario_result_of(name, std::move(report), yardstick);
  if (!nasdqn_host::path_exists(scenario_dir + "/report.html")) out->full_report = "summary.md";
  return true;
}

}  // namespace

bool study_scenario_present(const std::string& dir, const std::string& name) {
  const std::string scenario_dir = dir + "/" + name;
  // An empty runs/ (a scenario begun and stopped before its first episode)
  // counts only with a summary.json beside it; an unlistable one counts, so
  // that its error is reported.
  bool runs_here = false;
  std::string ignored;
  if (!run_files_present(scenario_dir, &runs_here, &ignored)) return true;
  return runs_here || nasdqn_host::path_exists(scenario_dir + "/summary.json");
}

bool build_study_report(const std::string& dir, const std::vector<std::string>& scenarios, std::string* error) {
  StudyContents study;
  for (const std::string& name : scenarios) {
    ScenarioResult s;
    if (!read_scenario(dir, name, &s, error)) return false;
    study.scenarios.push_back(std::move(s));
  }
  if (!nasdqn_host::make_dirs(dir + "/figures", error)) return false;
  std::vector<std::string> profiles;
  for (const ScenarioResult& s : study.scenarios) {
    profiles.push_back(performance_profile_svg(s));
    if (!nasdqn_host::write_file_atomic(dir + "/figures/performance_profile_" + s.name + ".svg", profiles.back(),
                                        error) ||
        !nasdqn_host::write_file_atomic(dir + "/figures/cost_plane_" + s.name + ".svg", cost_plane_svg(s), error)) {
      return false;
    }
  }
  return nasdqn_host::write_file_atomic(dir + "/study.md", study_markdown(study), error) &&
         nasdqn_host::write_file_atomic(dir + "/study.csv", study_csv(study), error) &&
         nasdqn_host::write_file_atomic(dir + "/study.html", study_html(study, profiles), error);
}

}  // namespace nasdqn_app
