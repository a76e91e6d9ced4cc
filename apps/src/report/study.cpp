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

// The report contents from the scenario's summary.json: the per-run
// metrics as its report computed them, judged with the windows and the
// threshold it was built with. That threshold must be the one the
// yardstick rule gives today, or the study would mix two definitions of
// episodes to threshold.
bool contents_from_summary(const std::string& scenario_dir, ConfigParams params, ReportOptions options,
                           ReportContents* out, std::string* error) {
  const std::string path = scenario_dir + "/summary.json";
  std::string text, why;
  if (nasdqn_host::read_file(path, &text, &why) != nasdqn_host::ReadResult::kRead) {
    *error = "no runs in " + scenario_dir + "/runs/ and no readable " + path + (why.empty() ? "" : ": " + why);
    return false;
  }
  SummaryRuns summary;
  if (!parse_summary_runs(text, &summary, &why)) {
    *error = path + ": " + why;
    return false;
  }
  if (summary.runs.empty()) {
    *error = path + " holds no runs";
    return false;
  }
  const double rule = options.metrics.threshold;
  if (!(std::fabs(summary.metrics.threshold - rule) <= 1e-9 * std::fabs(rule))) {
    *error = path + " judged episodes to threshold at " + fmt_num(summary.metrics.threshold) + ", this nasdqn at " +
             fmt_num(rule) + "; rebuild it from its runs (nasdqn report " + scenario_dir + ")";
    return false;
  }
  options.metrics = summary.metrics;
  options.bootstrap.resamples = summary.bootstrap.resamples;
  options.bootstrap.confidence = summary.bootstrap.confidence;
  *out = report_from_metrics(std::move(summary.runs), std::move(params), options);
  return true;
}

// Run files under scenario_dir/runs/ (an empty or absent runs/ has none);
// false with *error when runs/ exists but cannot be listed.
bool has_run_files(const std::string& scenario_dir, bool* any, std::string* error) {
  *any = false;
  if (!nasdqn_host::path_exists(scenario_dir + "/runs")) return true;
  std::vector<std::string> files;
  if (!nasdqn_host::list_files(scenario_dir + "/runs", &files, error)) return false;
  *any = !files.empty();
  return true;
}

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
  if (!has_run_files(scenario_dir, &runs_here, error)) return false;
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
  } else if (!contents_from_summary(scenario_dir, std::move(params), options, &report, error)) {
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
  if (!has_run_files(scenario_dir, &runs_here, &ignored)) return true;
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
