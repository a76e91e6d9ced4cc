// run.json and config.json (run_files.h) parsed from their text. Both are
// written atomically and end in '}', so a cut or damaged file does not
// parse and json_mini's error names the line and column. What parses is
// then checked member by member against what the run loop writes.
#include <cmath>
#include <set>

#include "report/deployed_network.h"
#include "report/json_mini.h"
#include "report/run_reader.h"
#include "report/text_fields.h"

namespace nasdqn_app {
namespace {

const char* kind_name(JsonKind k) {
  switch (k) {
    case JsonKind::kNull: return "null";
    case JsonKind::kBool: return "a boolean";
    case JsonKind::kNumber: return "a number";
    case JsonKind::kString: return "a string";
    case JsonKind::kArray: return "an array";
    case JsonKind::kObject: return "an object";
  }
  return "?";
}

// The largest count a double holds exactly; larger "counts" are damage.
constexpr double kMaxCount = 9007199254740992.0;  // 2^53

enum class Rule { kCount, kNonNegative, kFinite };

struct MemberReader {
  const JsonValue& object;
  const std::string& file;
  std::vector<std::string>* warnings;

  void warn(const std::string& what) const { warnings->push_back(file + ": " + what); }

  const JsonValue* get(const char* name, JsonKind kind, const char* expected, bool required) const {
    const JsonValue* v = json_member(object, name);
    if (v == nullptr) {
      if (required) warn("no " + std::string(name) + " member");
      return nullptr;
    }
    if (v->kind != kind) {
      warn(std::string(name) + " is " + kind_name(v->kind) + ", not " + expected + "; ignored");
      return nullptr;
    }
    return v;
  }

  // A number member into *out when it keeps `rule`; else *out is left
  // missing and a warning names the member.
  void number(const char* name, Rule rule, bool required, double* out) const {
    const JsonValue* v = get(name, JsonKind::kNumber, "a number", required);
    if (v == nullptr) return;
    const double x = v->number;
    const char* broken = nullptr;
    if (!std::isfinite(x)) {
      broken = "out of range";
    } else if (rule == Rule::kCount && (x < 0.0 || x != std::floor(x) || x > kMaxCount)) {
      broken = "not a whole number >= 0";
    } else if (rule == Rule::kNonNegative && x < 0.0) {
      broken = "not a number >= 0";
    }
    if (broken != nullptr) {
      warn(std::string(name) + " is " + quoted_field(v->text) + ", " + broken + "; ignored");
      return;
    }
    *out = x;
  }

  void flag(const char* name, bool required, bool* out, bool* present = nullptr) const {
    const JsonValue* v = get(name, JsonKind::kBool, "true or false", required);
    if (v == nullptr) return;
    *out = v->boolean;
    if (present != nullptr) *present = true;
  }
};

// One warning per name that appears more than once (json_member reads the
// first, as a reader of the file would expect nothing else to be there).
void warn_duplicates(const JsonValue& object, const std::string& file, std::vector<std::string>* warnings) {
  std::set<std::string> seen, reported;
  for (const auto& m : object.members) {
    if (!seen.insert(m.first).second && reported.insert(m.first).second && warnings != nullptr) {
      warnings->push_back(file + ": member " + quoted_field(m.first) + " appears more than once; the first is used");
    }
  }
}

// A run.json that names another run (a file copied or renamed by hand)
// would put that run's numbers under this one's name.
bool names_this_run(const MemberReader& r, const RunData& run) {
  if (const JsonValue* agent = r.get("agent", JsonKind::kString, "a string", true);
      agent != nullptr && agent->text != run.agent) {
    r.warn("agent is " + quoted_field(agent->text) + ", the file name says " + quoted_field(run.agent) +
           "; the file is ignored");
    return false;
  }
  double seed = RunSummaryFile::kMissing;
  r.number("seed", Rule::kCount, true, &seed);
  if (std::isfinite(seed) && seed != static_cast<double>(run.seed)) {
    r.warn("seed is " + json_number_literal(seed) + ", the file name says " + std::to_string(run.seed) +
           "; the file is ignored");
    return false;
  }
  return true;
}

// Written by finished runs only, so absent members are not warned about.
// A shape that is not one is ignored (a cost beside a wrong shape would be
// plotted at the wrong place); a cost that is not the shape's is kept and
// said, since which of the two is wrong cannot be told.
void read_deployed_network(const MemberReader& r, RunSummaryFile* s) {
  if (const JsonValue* arch = r.get("deployed_arch", JsonKind::kString, "a string", false); arch != nullptr) {
    nasdqn::ArchConfig c;
    if (parse_arch_text(arch->text, &c)) {
      s->deployed_arch = arch->text;
    } else {
      r.warn("deployed_arch is " + quoted_field(arch->text) + ", not a network shape such as 3x64-relu; ignored");
    }
  }
  r.number("deployed_macs", Rule::kCount, false, &s->deployed_macs);
  nasdqn::ArchConfig c;
  if (std::isfinite(s->deployed_macs) && parse_arch_text(s->deployed_arch, &c) &&
      s->deployed_macs != static_cast<double>(nasdqn::arch_macs(c))) {
    r.warn("deployed_macs " + json_number_literal(s->deployed_macs) + " is not the " +
           std::to_string(nasdqn::arch_macs(c)) + " multiply-accumulates of " + s->deployed_arch);
  }
}

// grow and race: the kept_* lists (run_files.h), all four the same length,
// each shape a network whose MACs kept_macs gives. Anything else is one
// warning and no list: a candidate beside the wrong evaluation would be
// worse than none.
void read_kept_networks(const MemberReader& r, RunSummaryFile* s) {
  const JsonValue* archs = r.get("kept_archs", JsonKind::kString, "a string", false);
  if (archs == nullptr) return;
  const JsonValue* macs = r.get("kept_macs", JsonKind::kString, "a string", true);
  const JsonValue* evals = r.get("kept_train_evals", JsonKind::kString, "a string", true);
  const JsonValue* greedy = r.get("kept_greedy_means", JsonKind::kString, "a string", true);
  if (macs == nullptr || evals == nullptr || greedy == nullptr) return;
  const std::vector<std::string> a = split_fields(archs->text, ';'), m = split_fields(macs->text, ';'),
                                 e = split_fields(evals->text, ';'), g = split_fields(greedy->text, ';');
  if (m.size() != a.size() || e.size() != a.size() || g.size() != a.size()) {
    r.warn("kept_archs, kept_macs, kept_train_evals and kept_greedy_means differ in length; ignored");
    return;
  }
  KeptNetworks kept;
  for (std::size_t k = 0; k < a.size(); ++k) {
    nasdqn::ArchConfig c;
    KeptNetwork n;
    n.arch = a[k];
    if (!parse_arch_text(a[k], &c) || !parse_number_text(m[k], &n.macs) ||
        n.macs != static_cast<double>(nasdqn::arch_macs(c)) || !parse_number_text(e[k], &n.train_eval) ||
        !parse_number_text(g[k], &n.greedy_mean)) {
      r.warn("kept network " + std::to_string(k) + " (" + quoted_field(a[k]) + ") is malformed; the kept lists are ignored");
      return;
    }
    kept.networks.push_back(n);
  }
  r.number("grow_random_return", Rule::kFinite, false, &kept.random_return);
  s->kept = kept;
}

}  // namespace

void parse_run_json_text(const std::string& text, const std::string& file_name, RunData* run) {
  JsonValue v;
  std::string error;
  if (!parse_json(text, &v, &error)) {
    run->warnings.push_back(file_name + " " + error + "; ignored");
    return;
  }
  if (v.kind != JsonKind::kObject) {
    run->warnings.push_back(file_name + ": " + kind_name(v.kind) + ", not a JSON object; ignored");
    return;
  }
  warn_duplicates(v, file_name, &run->warnings);
  const MemberReader r{v, file_name, &run->warnings};
  if (!names_this_run(r, *run)) return;
  run->has_run_json = true;
  RunSummaryFile& s = run->summary;
  r.number("episodes_planned", Rule::kCount, true, &s.episodes_planned);
  r.number("episodes_done", Rule::kCount, true, &s.episodes_done);
  r.number("switches", Rule::kCount, true, &s.switches);
  r.number("train_seconds", Rule::kNonNegative, true, &s.train_seconds);
  r.number("switch_seconds", Rule::kNonNegative, true, &s.switch_seconds);
  r.number("greedy_mean", Rule::kFinite, false, &s.greedy_mean);
  r.number("greedy_std", Rule::kNonNegative, false, &s.greedy_std);
  r.number("greedy_mean_post_update", Rule::kFinite, false, &s.greedy_mean_post_update);
  r.flag("final_switch", false, &s.final_switch);
  r.flag("finished", true, &s.finished, &s.has_finished);
  read_deployed_network(r, &s);
  read_kept_networks(r, &s);
  bool diverged = false;
  r.flag("diverged", false, &diverged);
  if (diverged) {
    r.number("diverged_episode", Rule::kCount, true, &s.diverged_episode);
    if (const JsonValue* what = r.get("diverged_what", JsonKind::kString, "a string", true); what != nullptr) {
      s.diverged_what = what->text;
    }
    if (!std::isfinite(s.diverged_episode)) s.diverged_episode = 0;  // said, but not where
  }

  // Contradictions are kept (which member is wrong cannot be told) and
  // said; the report's own checks then compare them with the CSVs.
  const auto num = [](double x) { return json_number_literal(x); };
  if (s.episodes_done > s.episodes_planned) {
    r.warn("episodes_done " + num(s.episodes_done) + " is more than episodes_planned " + num(s.episodes_planned));
  }
  if (s.has_finished && s.finished && std::isfinite(s.episodes_done) && std::isfinite(s.episodes_planned) &&
      s.episodes_done != s.episodes_planned) {
    r.warn("finished is true but episodes_done " + num(s.episodes_done) + " is not episodes_planned " +
           num(s.episodes_planned));
  }
  if (s.switch_seconds > s.train_seconds) {
    r.warn("switch_seconds " + num(s.switch_seconds) + " is more than train_seconds " + num(s.train_seconds));
  }
}

bool parse_config_text(const std::string& text, const std::string& file_name,
                       std::vector<std::pair<std::string, std::string>>* params, std::vector<std::string>* warnings,
                       std::string* error) {
  params->clear();
  JsonValue v;
  std::string why;
  if (!parse_json(text, &v, &why)) {
    if (error != nullptr) *error = file_name + " " + why;
    return false;
  }
  if (v.kind != JsonKind::kObject) {
    if (error != nullptr) *error = file_name + ": " + kind_name(v.kind) + ", not a JSON object";
    return false;
  }
  // Kept once, the first: --resume would otherwise apply the last and the
  // report show both.
  warn_duplicates(v, file_name, warnings);
  std::set<std::string> seen;
  for (const auto& m : v.members) {
    if (!seen.insert(m.first).second) continue;
    const JsonKind k = m.second.kind;
    if (warnings != nullptr && (k == JsonKind::kNull || k == JsonKind::kArray || k == JsonKind::kObject)) {
      warnings->push_back(file_name + ": " + quoted_field(m.first) + " is " + kind_name(k) +
                          ", not a parameter value; shown as written");
    } else if (warnings != nullptr && k == JsonKind::kNumber && !std::isfinite(m.second.number)) {
      warnings->push_back(file_name + ": " + quoted_field(m.first) + " is " + quoted_field(m.second.text) +
                          ", out of range; shown as written");
    }
    params->emplace_back(m.first, json_display_text(m.second));
  }
  return true;
}

}  // namespace nasdqn_app
