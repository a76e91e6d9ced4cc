#include "report/summary_parse.h"

#include <cmath>
#include <limits>
#include <utility>

#include "report/deployed_network.h"
#include "report/json_mini.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reads members of one object, remembering the first problem.
struct Fields {
  const JsonValue& object;
  std::string where;
  std::string* error;

  bool fail(const std::string& key, const char* what) {
    if (error->empty()) *error = where + ": \"" + key + "\" " + what;
    return false;
  }
  // A number, or NaN for null (how the writer spells a missing value).
  double number(const std::string& key) {
    const JsonValue* v = json_member(object, key);
    if (v == nullptr) {
      fail(key, "is missing");
      return kNaN;
    }
    if (v->kind == JsonKind::kNull) return kNaN;
    if (v->kind != JsonKind::kNumber) {
      fail(key, "is not a number");
      return kNaN;
    }
    return v->number;
  }
  // A count: a whole number >= 0 (null allowed when `nullable`).
  bool count(const std::string& key, std::size_t* out, bool nullable = false, bool* present = nullptr) {
    const JsonValue* v = json_member(object, key);
    if (present != nullptr) *present = false;
    if (v == nullptr) return fail(key, "is missing");
    if (v->kind == JsonKind::kNull) return nullable ? true : fail(key, "is null");
    if (v->kind != JsonKind::kNumber || !(v->number >= 0.0) || v->number != std::floor(v->number) ||
        v->number > 1e15) {
      return fail(key, "is not a count");
    }
    *out = static_cast<std::size_t>(v->number);
    if (present != nullptr) *present = true;
    return true;
  }
  const JsonValue* member(const std::string& key, JsonKind kind, bool nullable) {
    const JsonValue* v = json_member(object, key);
    if (v == nullptr) {
      fail(key, "is missing");
      return nullptr;
    }
    if (v->kind == JsonKind::kNull && nullable) return nullptr;
    if (v->kind != kind) {
      fail(key, "has the wrong type");
      return nullptr;
    }
    return v;
  }
};

bool parse_switch_cost(const JsonValue& v, const std::string& where, RunSwitchCost* out, std::string* error) {
  Fields f{v, where + " switch_cost", error};
  f.count("excluded", &out->excluded);
  out->mean_dip = f.number("mean_dip");
  out->ratio = f.number("ratio");
  out->median_recovery = f.number("median_recovery");
  f.count("never_recovered", &out->never_recovered);
  const JsonValue* list = f.member("switches", JsonKind::kArray, false);
  if (list == nullptr) return false;
  for (const JsonValue& item : list->items) {
    if (item.kind != JsonKind::kObject) return f.fail("switches", "holds a non-object");
    Fields s{item, f.where + " switch", error};
    SwitchCost c;
    std::size_t episode = 0, recovery = 0;
    bool recovered = false;
    s.count("episode", &episode);
    c.episode = static_cast<unsigned>(episode);
    c.before = s.number("before");
    c.after = s.number("after");
    c.dip = s.number("dip");
    c.ratio = s.number("ratio");
    s.count("recovery", &recovery, true, &recovered);
    if (recovered) c.recovery = recovery;
    out->switches.push_back(c);
  }
  return error->empty();
}

// grow and race runs: "kept" (absent: none kept).
bool parse_kept(Fields& f, RunMetrics* m) {
  const JsonValue* kept = json_member(f.object, "kept");
  if (kept == nullptr) return true;
  if (kept->kind != JsonKind::kObject) return f.fail("kept", "is not an object");
  Fields k{*kept, f.where + " kept", f.error};
  m->kept.random_return = k.number("random_return");
  const JsonValue* list = k.member("networks", JsonKind::kArray, false);
  if (list == nullptr) return false;
  for (const JsonValue& item : list->items) {
    if (item.kind != JsonKind::kObject) return k.fail("networks", "holds a non-object");
    Fields n{item, k.where + " network", f.error};
    KeptNetwork net;
    const JsonValue* arch = n.member("arch", JsonKind::kString, false);
    nasdqn::ArchConfig c;
    if (arch == nullptr || !parse_arch_text(arch->text, &c)) return n.fail("arch", "is not a network shape");
    net.arch = arch->text;
    net.macs = n.number("macs");
    net.train_eval = n.number("train_eval");
    net.greedy_mean = n.number("greedy_mean");
    if (!f.error->empty()) return false;
    m->kept.networks.push_back(net);
  }
  return true;
}

// race runs: "race" (absent: not a race).
bool parse_race(Fields& f, RunMetrics* m) {
  const JsonValue* race = json_member(f.object, "race");
  if (race == nullptr) return true;
  if (race->kind != JsonKind::kObject) return f.fail("race", "is not an object");
  Fields r{*race, f.where + " race", f.error};
  m->race.present = true;
  r.count("checks", &m->race.checks);
  r.count("promotions", &m->race.promotions);
  m->race.tandem_gap = r.number("tandem_gap");
  r.count("gap_checks", &m->race.gap_checks);
  return f.error->empty();
}

// Members later versions added, so absent is allowed: the files a run had
// (all false when not recorded), and its deployed network (unknown when not
// recorded, then completed for the fixed agents as for a run read from its
// files: deployed_network.h).
bool parse_later_members(Fields& f, RunMetrics* m) {
  if (const JsonValue* files = json_member(f.object, "files"); files != nullptr) {
    if (files->kind != JsonKind::kObject) return f.fail("files", "is not an object");
    const auto flag = [&](const char* name, bool* out) {
      const JsonValue* v = json_member(*files, name);
      if (v != nullptr && v->kind == JsonKind::kBool) *out = v->boolean;
      return v == nullptr || v->kind == JsonKind::kBool ||
             f.fail(std::string("files.") + name, "is not true or false");
    };
    if (!flag("episodes", &m->files.episodes) || !flag("decisions", &m->files.decisions) ||
        !flag("run_json", &m->files.run_json)) {
      return false;
    }
  }
  if (const JsonValue* arch = json_member(f.object, "deployed_arch");
      arch != nullptr && arch->kind != JsonKind::kNull) {
    nasdqn::ArchConfig c;
    if (arch->kind != JsonKind::kString || !parse_arch_text(arch->text, &c)) {
      return f.fail("deployed_arch", "is not a network shape such as 3x64-relu");
    }
    m->deployed_arch = arch->text;
  }
  if (json_member(f.object, "deployed_macs") != nullptr) {
    std::size_t macs = 0;
    bool known = false;
    if (!f.count("deployed_macs", &macs, true, &known)) return false;
    if (known) m->deployed_macs = static_cast<double>(macs);
  }
  complete_deployed_network(m->agent, &m->deployed_arch, &m->deployed_macs);
  if (const JsonValue* d = json_member(f.object, "diverged_episode"); d != nullptr) {
    std::size_t episode = 0;
    if (!f.count("diverged_episode", &episode)) return false;
    m->diverged_episode = static_cast<double>(episode);
  }
  return parse_kept(f, m) && parse_race(f, m);
}

bool parse_run(const JsonValue& v, std::size_t index, RunMetrics* m, std::string* error) {
  const std::string where = "runs[" + std::to_string(index) + "]";
  if (v.kind != JsonKind::kObject) {
    *error = where + " is not an object";
    return false;
  }
  Fields f{v, where, error};
  const JsonValue* agent = f.member("agent", JsonKind::kString, false);
  if (agent != nullptr) m->agent = agent->text;
  std::size_t seed = 0, ett = 0;
  bool reached = false;
  f.count("seed", &seed);
  m->seed = static_cast<unsigned>(seed);
  f.count("episodes", &m->episodes);
  m->final_mean = f.number("final_mean");
  m->final_std = f.number("final_std");
  m->peak = f.number("peak");
  f.count("episodes_to_threshold", &ett, true, &reached);
  if (reached) m->episodes_to_threshold = ett;
  m->train_seconds = f.number("train_seconds");
  m->switch_seconds = f.number("switch_seconds");
  f.count("updates", &m->updates, true);
  f.count("switches", &m->switches, true);
  m->greedy_mean = f.number("greedy_mean");
  m->greedy_std = f.number("greedy_std");
  if (!error->empty() || !parse_later_members(f, m)) return false;
  const JsonValue* cost = f.member("switch_cost", JsonKind::kObject, true);
  if (!error->empty()) return false;
  m->has_switch_cost = cost != nullptr;
  return cost == nullptr || parse_switch_cost(*cost, where, &m->switch_cost, error);
}

}  // namespace

bool parse_summary_runs(const std::string& text, SummaryRuns* result, std::string* error) {
  *result = SummaryRuns{};
  error->clear();
  SummaryRuns read;  // moved to *result only when all of it parsed
  SummaryRuns* out = &read;
  JsonValue root;
  std::string why;
  if (!parse_json(text, &root, &why)) {
    *error = why;
    return false;
  }
  if (root.kind != JsonKind::kObject) {
    *error = "not a JSON object";
    return false;
  }
  const JsonValue* params = json_member(root, "parameters");
  const JsonValue* runs = json_member(root, "runs");
  if (params == nullptr || params->kind != JsonKind::kObject) {
    *error = "no \"parameters\" object";
    return false;
  }
  if (runs == nullptr || runs->kind != JsonKind::kArray) {
    *error = "no \"runs\" array";
    return false;
  }
  Fields p{*params, "parameters", error};
  p.count("final_window", &out->metrics.final_window);
  p.count("rolling_window", &out->metrics.rolling_window);
  out->metrics.threshold = p.number("threshold");
  p.count("switch_window", &out->metrics.switch_cost.window);
  out->metrics.switch_cost.tolerance = p.number("switch_tolerance");
  p.count("bootstrap_resamples", &out->bootstrap.resamples);
  out->bootstrap.confidence = p.number("confidence");
  if (!error->empty()) return false;
  if (!std::isfinite(out->metrics.threshold) || !(out->bootstrap.confidence > 0.0 && out->bootstrap.confidence < 1.0)) {
    *error = "parameters: threshold or confidence out of range";
    return false;
  }
  // The configuration the runs were made with, as config.json's members
  // (the writer quotes every value; summaries without it have none).
  if (const JsonValue* config = json_member(root, "config"); config != nullptr) {
    if (config->kind != JsonKind::kObject) {
      *error = "\"config\" is not an object";
      return false;
    }
    for (const auto& member : config->members) out->config.emplace_back(member.first, json_display_text(member.second));
  }
  for (std::size_t k = 0; k < runs->items.size(); ++k) {
    RunMetrics m;
    if (!parse_run(runs->items[k], k, &m, error)) return false;
    m.final_count = m.episodes < out->metrics.final_window ? m.episodes : out->metrics.final_window;
    out->runs.push_back(m);
  }
  *result = std::move(read);
  return true;
}

}  // namespace nasdqn_app
