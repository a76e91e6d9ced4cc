#include "report/kept_summaries.h"

#include <cmath>
#include <set>
#include <utility>

#include "common/path_join.h"
#include "host/host.h"
#include "report/json_mini.h"
#include "report/report_format.h"
#include "report/summary_parse.h"

namespace nasdqn_app {
namespace {

// Whether any run of the file would be kept, from its agents alone: a
// summary.json that keeps nothing (a run directory's own previous report,
// perhaps of an older format) is not parsed further, so it can never stop
// the report that rewrites it.
bool keeps_any(const JsonValue& root, const std::vector<RunData>& runs, const ConfigMembers& config) {
  // An entry without a seed (not a summary this program wrote) counts as
  // replaced when its agent has runs here or is named in config.json.
  std::set<std::string> here;
  for (const RunData& run : runs) here.insert(run.agent);
  for (const std::string& agent : comma_items(value_of(config, "agents"))) here.insert(agent);
  SummaryRuns names;
  const JsonValue* list = json_member(root, "runs");
  if (list == nullptr || list->kind != JsonKind::kArray) return false;
  for (const JsonValue& run : list->items) {
    const JsonValue* agent = run.kind == JsonKind::kObject ? json_member(run, "agent") : nullptr;
    const JsonValue* seed = run.kind == JsonKind::kObject ? json_member(run, "seed") : nullptr;
    RunMetrics m;
    if (agent != nullptr && agent->kind == JsonKind::kString) m.agent = agent->text;
    const bool has_seed = seed != nullptr && seed->kind == JsonKind::kNumber && seed->number >= 0.0 &&
                          seed->number <= 4294967295.0 && seed->number == static_cast<double>(static_cast<unsigned>(seed->number));
    if (!has_seed && here.count(m.agent) != 0) continue;
    if (has_seed) m.seed = static_cast<unsigned>(seed->number);
    names.runs.push_back(m);
  }
  return !kept_summary_runs(names, runs, config).empty();
}

}  // namespace

bool assemble_with_kept_summaries(const std::string& dir, std::vector<RunData> runs, ConfigMembers config,
                                  const ReportOptions& options, ReportContents* out, std::string* error) {
  const std::string path = joined_path(dir, "summary.json");
  std::string text, why;
  const nasdqn_host::ReadResult read = nasdqn_host::read_file(path, &text, &why);
  if (read == nasdqn_host::ReadResult::kFailed) {
    *error = why;
    return false;
  }
  JsonValue root;
  if (read == nasdqn_host::ReadResult::kMissing || (parse_json(text, &root, &why) && !keeps_any(root, runs, config))) {
    *out = assemble_report(std::move(runs), std::move(config), options);
    return true;
  }
  // Written atomically, so a file that does not parse was damaged after
  // the fact; it may hold the only copy of runs made elsewhere, so it is
  // not overwritten unasked.
  const std::string keep_hint = "; move it away to report " + joined_path(dir, "runs/") + " alone";
  SummaryRuns summary;
  if (!parse_summary_runs(text, &summary, &why)) {
    *error = path + ": " + why + keep_hint;
    return false;
  }
  if (const std::string conflict = config_conflict(config, summary.config); !conflict.empty()) {
    *error = dir + ": " + conflict + "; only agents, seeds and grow.*, deploy.*, race.*, select.* may differ";
    return false;
  }
  if (const std::string conflict = judging_conflict(summary, options); !conflict.empty()) {
    *error = path + ": " + conflict + keep_hint;
    return false;
  }
  std::vector<RunMetrics> kept = kept_summary_runs(summary, runs, config);
  const std::string note = kept_runs_note(kept);
  ReportContents r = assemble_report(std::move(runs), std::move(kept), config, options);
  r.params = combined_config(config, summary.config, r.run_metrics);
  r.warnings.push_back(note);
  *out = std::move(r);
  return true;
}

namespace {

// dir/summary.json read and parsed; false with *error naming the file
// (`unreadable` + its path when it cannot be read).
bool read_summary(const std::string& dir, const std::string& unreadable, SummaryRuns* out, std::string* error) {
  const std::string path = joined_path(dir, "summary.json");
  std::string text, why;
  if (nasdqn_host::read_file(path, &text, &why) != nasdqn_host::ReadResult::kRead) {
    *error = unreadable + path + (why.empty() ? "" : ": " + why);
    return false;
  }
  if (!parse_summary_runs(text, out, &why)) {
    *error = path + ": " + why;
    return false;
  }
  return true;
}

}  // namespace

bool read_summary_config(const std::string& dir, ConfigMembers* config, std::string* error) {
  SummaryRuns summary;
  if (!read_summary(dir, "cannot read ", &summary, error)) return false;
  *config = std::move(summary.config);
  return true;
}

bool report_from_summary_json(const std::string& dir, ConfigMembers params, ReportOptions options, ReportContents* out,
                              std::string* error) {
  SummaryRuns summary;
  if (!read_summary(dir, "no runs in " + dir + "/runs/ and no readable ", &summary, error)) return false;
  const std::string path = joined_path(dir, "summary.json");
  if (summary.runs.empty()) {
    *error = path + " holds no runs";
    return false;
  }
  const double rule = options.metrics.threshold;
  if (!(std::fabs(summary.metrics.threshold - rule) <= 1e-9 * std::fabs(rule))) {
    *error = path + " judged episodes to threshold at " + fmt_num(summary.metrics.threshold) + ", this nasdqn at " +
             fmt_num(rule) + "; rebuild it from its runs (nasdqn report " + dir + ")";
    return false;
  }
  options.metrics = summary.metrics;
  options.bootstrap.resamples = summary.bootstrap.resamples;
  options.bootstrap.confidence = summary.bootstrap.confidence;
  // The configuration the summaries were made with (the agents and seeds
  // of every run), not config.json's, which names only the runs made there
  // last; config.json's only where the summary records none.
  if (!summary.config.empty()) params = std::move(summary.config);
  *out = report_from_metrics(std::move(summary.runs), std::move(params), options);
  return true;
}

bool run_files_present(const std::string& dir, bool* any, std::string* error) {
  *any = false;
  if (!nasdqn_host::path_exists(dir + "/runs")) return true;
  std::vector<std::string> files;
  if (!nasdqn_host::list_files(dir + "/runs", &files, error)) return false;
  *any = !files.empty();
  return true;
}

}  // namespace nasdqn_app
