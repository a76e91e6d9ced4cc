#include "report/combine.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/param_table.h"
#include "nasdqn/config_fields.h"
#include "report/report_agents.h"
#include "report/report_format.h"
#include "report/text_fields.h"

namespace nasdqn_app {

const std::string* value_of(const ConfigMembers& config, const std::string& key) {
  for (const auto& member : config) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

std::vector<std::string> comma_items(const std::string* list) {
  std::vector<std::string> out;
  if (list == nullptr || list->empty()) return out;
  for (const std::string& item : split_fields(*list, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

namespace {

// The lists of what was run; combining is adding to them.
bool is_run_list(const std::string& key) { return key == "agents" || key == "seeds"; }

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

// Relative, as study.cpp compares thresholds: a threshold derived from a
// DP optimum may differ in its last bits between two builds.
bool same_number(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::fmax(std::fabs(a), std::fabs(b)); }

}  // namespace

bool is_new_agent_parameter(const std::string& key) {
  const nasdqn::ConfigField* f = nasdqn::config_field_find(key.c_str());
  return f != nullptr && f->agents != 0;
}

namespace {

// What a configuration that lacks `key` ran with: the value of runs made
// before the field existed, or, for a field written only away from its
// default, the default (null when absence says nothing).
std::string absent_value(const std::string& key) {
  const nasdqn::ConfigField* f = nasdqn::config_field_find(key.c_str());
  if (f == nullptr) return "";
  if (f->absent_value[0] != '\0') return f->absent_value;
  if (f->in_file == nasdqn::FieldInFile::kIfNotDefault) return get_param(nasdqn::TrainerConfig{}, key);
  return "";
}

bool absent_means_default(const std::string& key, const std::string& value) {
  const std::string d = absent_value(key);
  return !d.empty() && value == d;
}

}  // namespace

std::string config_conflict(const ConfigMembers& runs_config, const ConfigMembers& summary_config,
                            const std::string& runs_side) {
  if (summary_config.empty()) {
    return "summary.json records no configuration (\"config\"), so its runs cannot be checked against " + runs_side;
  }
  const auto shared = [](const std::string& key) { return !is_run_list(key) && !is_new_agent_parameter(key); };
  for (const auto& member : runs_config) {
    if (!shared(member.first)) continue;
    const std::string* other = value_of(summary_config, member.first);
    if (other == nullptr) {
      if (absent_means_default(member.first, member.second)) continue;
      return member.first + " is " + member.second + " in " + runs_side + " and absent from summary.json";
    }
    if (*other != member.second) {
      return member.first + " is " + member.second + " in " + runs_side + " and " + *other + " in summary.json";
    }
  }
  for (const auto& member : summary_config) {
    if (shared(member.first) && value_of(runs_config, member.first) == nullptr &&
        !absent_means_default(member.first, member.second)) {
      return member.first + " is absent from " + runs_side + " and " + member.second + " in summary.json";
    }
  }
  return "";
}

std::string judging_conflict(const SummaryRuns& summary, const ReportOptions& options) {
  const MetricsConfig& mine = options.metrics;
  const MetricsConfig& theirs = summary.metrics;
  const auto line = [](const std::string& what, double in_summary, double here) {
    return "summary.json judged " + what + " at " + fmt_num(in_summary) + ", this report at " + fmt_num(here);
  };
  if (!same_number(theirs.threshold, mine.threshold)) {
    return line("episodes to threshold", theirs.threshold, mine.threshold);
  }
  if (theirs.final_window != mine.final_window) {
    return line("the final window", static_cast<double>(theirs.final_window), static_cast<double>(mine.final_window));
  }
  if (theirs.rolling_window != mine.rolling_window) {
    return line("the rolling window", static_cast<double>(theirs.rolling_window),
                static_cast<double>(mine.rolling_window));
  }
  if (theirs.switch_cost.window != mine.switch_cost.window) {
    return line("the switch window", static_cast<double>(theirs.switch_cost.window),
                static_cast<double>(mine.switch_cost.window));
  }
  if (!same_number(theirs.switch_cost.tolerance, mine.switch_cost.tolerance)) {
    return line("the switch tolerance", theirs.switch_cost.tolerance, mine.switch_cost.tolerance);
  }
  if (summary.bootstrap.resamples != options.bootstrap.resamples) {
    return line("bootstrap resamples", static_cast<double>(summary.bootstrap.resamples),
                static_cast<double>(options.bootstrap.resamples));
  }
  if (!same_number(summary.bootstrap.confidence, options.bootstrap.confidence)) {
    return line("the confidence", summary.bootstrap.confidence, options.bootstrap.confidence);
  }
  return "";
}

std::vector<RunMetrics> kept_summary_runs(const SummaryRuns& summary, const std::vector<RunData>& runs,
                                          const ConfigMembers& runs_config) {
  // A run is replaced by a run of the same agent and seed, or by the
  // configuration's promise of one (its agents x its seeds, run or still
  // to run): so a study can add seeds to an agent the summary holds.
  std::set<std::pair<std::string, unsigned long long>> replaced;
  for (const RunData& run : runs) replaced.insert({run.agent, run.seed});
  std::set<unsigned long long> seeds;
  for (const std::string& seed : comma_items(value_of(runs_config, "seeds"))) {
    unsigned long long s = 0;
    if (parse_whole_text(seed, 999999999ull, &s)) seeds.insert(s);
  }
  std::set<std::string> agents;
  for (const std::string& agent : comma_items(value_of(runs_config, "agents"))) agents.insert(agent);
  std::vector<RunMetrics> kept;
  for (const RunMetrics& m : summary.runs) {
    const bool promised = agents.count(m.agent) != 0 && seeds.count(m.seed) != 0;
    if (!promised && replaced.count({m.agent, m.seed}) == 0) kept.push_back(m);
  }
  return kept;
}

ConfigMembers combined_config(const ConfigMembers& runs_config, const ConfigMembers& summary_config,
                              const std::vector<RunMetrics>& all_runs) {
  std::vector<std::string> agents = comma_items(value_of(runs_config, "agents"));
  std::set<unsigned long long> seeds;
  for (const std::string& seed : comma_items(value_of(runs_config, "seeds"))) {
    unsigned long long s = 0;
    if (parse_whole_text(seed, 999999999ull, &s)) seeds.insert(s);
  }
  for (const RunMetrics& m : all_runs) {
    agents.push_back(m.agent);
    seeds.insert(m.seed);
  }
  std::vector<std::string> seed_texts;
  for (const unsigned long long s : seeds) seed_texts.push_back(std::to_string(s));

  ConfigMembers out;
  for (const auto& member : runs_config) {
    if (member.first == "agents") {
      out.emplace_back(member.first, joined(ordered_agents(agents)));
    } else if (member.first == "seeds") {
      out.emplace_back(member.first, joined(seed_texts));
    } else {
      out.push_back(member);
    }
  }
  for (const auto& member : summary_config) {
    if (is_new_agent_parameter(member.first) && value_of(runs_config, member.first) == nullptr) out.push_back(member);
  }
  return out;
}

std::string kept_runs_note(const std::vector<RunMetrics>& kept) {
  std::vector<std::string> names;
  for (const RunMetrics& m : kept) names.push_back(m.agent);
  std::string agents;
  for (const std::string& a : ordered_agents(names)) agents += (agents.empty() ? "" : ", ") + a;
  return count_of(kept.size(), "run", "runs") + " of " + agents +
         " from summary.json (made with the configuration recorded there; their run files are not in runs/): "
         "no learning curves, architecture timelines or file checks for them";
}

}  // namespace nasdqn_app
