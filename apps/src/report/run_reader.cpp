#include "report/run_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "host/host.h"
#include "report/json_mini.h"
#include "run/run_files.h"

namespace nasdqn_app {
namespace {

// A damaged file should not bury the report in thousands of identical lines.
constexpr std::size_t kMaxWarningsPerFile = 5;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = line.find(sep, start);
    if (at == std::string::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, at - start));
    start = at + 1;
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines = split(text, '\n');
  for (std::string& l : lines) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
  }
  return lines;
}

bool to_double(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  *out = v;
  return true;
}

bool to_unsigned(const std::string& text, unsigned* out) {
  if (text.empty() || text.size() > 9) return false;
  unsigned v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10u + static_cast<unsigned>(c - '0');
  }
  *out = v;
  return true;
}

int column(const std::vector<std::string>& header, const char* name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::string& field(const std::vector<std::string>& row, int index) {
  static const std::string kEmpty;
  return index < 0 ? kEmpty : row[static_cast<std::size_t>(index)];
}

struct WarningSink {
  std::vector<std::string>* out;
  std::string file;
  std::size_t count = 0;

  void add(std::size_t line, const std::string& what) {
    ++count;
    if (count <= kMaxWarningsPerFile) {
      out->push_back(file + " line " + std::to_string(line) + ": " + what);
    }
  }
  void finish() {
    if (count > kMaxWarningsPerFile) {
      out->push_back(file + ": " + std::to_string(count - kMaxWarningsPerFile) + " more lines skipped");
    }
  }
};

void read_episodes(const std::string& path, const std::string& file_name, RunData* run) {
  std::string text;
  if (!nasdqn_host::read_file(path, &text)) return;
  const std::vector<std::string> lines = lines_of(text);
  const std::vector<std::string> header = split(lines[0], ',');
  const int c_return = column(header, "return");
  if (c_return < 0) {
    run->warnings.push_back(file_name + ": no 'return' column in the header; episodes ignored");
    return;
  }
  run->has_episodes = true;
  const int c_layers = column(header, "layers");
  const int c_units = column(header, "units");
  const int c_activation = column(header, "activation");
  WarningSink warn{&run->warnings, file_name};
  std::size_t non_finite = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::vector<std::string> row = split(lines[i], ',');
    double ret = 0.0;
    if (row.size() != header.size()) {
      warn.add(i + 1, "expected " + std::to_string(header.size()) + " fields, found " +
                          std::to_string(row.size()) + "; skipped");
      continue;
    }
    if (!to_double(field(row, c_return), &ret)) {
      warn.add(i + 1, "return is not a number; skipped");
      continue;
    }
    // Kept, not skipped: dropping the row would shift every later episode.
    // A diverged run's metrics then come out as NaN (empty) rather than as
    // a flattering number computed around the hole.
    if (!std::isfinite(ret)) ++non_finite;
    run->returns.push_back(ret);
    run->arch.push_back(c_layers < 0 || c_units < 0 || c_activation < 0
                            ? std::string()
                            : run_arch_name(field(row, c_layers), field(row, c_units),
                                            field(row, c_activation)));
  }
  warn.finish();
  if (non_finite > 0) {
    run->warnings.push_back(file_name + ": " + std::to_string(non_finite) +
                            " non-finite returns (nan/inf); metrics over them are empty");
  }
}

bool to_flag(const std::string& text) { return text == "1" || text == "true"; }

void read_decisions(const std::string& path, const std::string& file_name, RunData* run) {
  std::string text;
  if (!nasdqn_host::read_file(path, &text)) return;
  run->has_decisions = true;
  const std::vector<std::string> lines = lines_of(text);
  const std::vector<std::string> header = split(lines[0], ',');
  const int c_update = column(header, "update");
  const int c_episode = column(header, "episode");
  const int c_previous = column(header, "previous");
  const int c_chosen = column(header, "chosen");
  const int c_explored = column(header, "explored");
  const int c_switched = column(header, "switched");
  const int c_mode = column(header, "transfer_mode");
  const int c_exact = column(header, "transfer_exact");
  const int c_drift_max = column(header, "q_drift_max");
  const int c_rel = column(header, "q_drift_rel_rmse");
  const int c_agree = column(header, "greedy_agreement");
  const int c_steps = column(header, "distill_steps");
  const int c_rel_after = column(header, "q_drift_rel_rmse_after");
  const int c_agree_after = column(header, "greedy_agreement_after");
  const int c_refused = column(header, "refused");
  if (c_episode < 0) {
    run->warnings.push_back(file_name + ": no 'episode' column in the header; decisions ignored");
    run->has_decisions = false;
    return;
  }
  WarningSink warn{&run->warnings, file_name};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::vector<std::string> row = split(lines[i], ',');
    if (row.size() != header.size()) {
      warn.add(i + 1, "expected " + std::to_string(header.size()) + " fields, found " +
                          std::to_string(row.size()) + "; skipped");
      continue;
    }
    DecisionRow d;
    if (!to_unsigned(field(row, c_episode), &d.episode)) {
      warn.add(i + 1, "episode is not a whole number; skipped");
      continue;
    }
    if (c_update >= 0 && !to_unsigned(field(row, c_update), &d.update)) d.update = 0;
    d.previous = field(row, c_previous);
    d.chosen = field(row, c_chosen);
    d.explored = to_flag(field(row, c_explored));
    d.switched = to_flag(field(row, c_switched));
    if (c_mode >= 0) d.transfer_mode = field(row, c_mode);
    d.transfer_exact = to_flag(field(row, c_exact));
    d.refused = to_flag(field(row, c_refused));
    if (c_steps >= 0 && !to_unsigned(field(row, c_steps), &d.distill_steps)) d.distill_steps = 0;
    const std::pair<int, double*> numbers[] = {{c_drift_max, &d.q_drift_max},
                                               {c_rel, &d.q_drift_rel_rmse},
                                               {c_agree, &d.greedy_agreement},
                                               {c_rel_after, &d.q_drift_rel_rmse_after},
                                               {c_agree_after, &d.greedy_agreement_after}};
    for (const auto& n : numbers) {
      if (n.first >= 0 && !to_double(field(row, n.first), n.second)) *n.second = RunSummaryFile::kMissing;
    }
    run->decisions.push_back(d);
  }
  warn.finish();
}

void read_run_json(const std::string& path, const std::string& file_name, RunData* run) {
  std::string text;
  if (!nasdqn_host::read_file(path, &text)) return;
  JsonValue v;
  std::string error;
  if (!parse_json(text, &v, &error) || v.kind != JsonKind::kObject) {
    run->warnings.push_back(file_name + ": not a JSON object (" + (error.empty() ? "wrong type" : error) +
                            "); ignored");
    return;
  }
  run->has_run_json = true;
  RunSummaryFile& s = run->summary;
  json_member_number(v, "episodes_planned", &s.episodes_planned);
  json_member_number(v, "episodes_done", &s.episodes_done);
  json_member_number(v, "train_seconds", &s.train_seconds);
  json_member_number(v, "switch_seconds", &s.switch_seconds);
  json_member_number(v, "switches", &s.switches);
  json_member_number(v, "greedy_mean", &s.greedy_mean);
  json_member_number(v, "greedy_mean_post_update", &s.greedy_mean_post_update);
  if (const JsonValue* fs = json_member(v, "final_switch"); fs != nullptr && fs->kind == JsonKind::kBool) {
    s.final_switch = fs->boolean;
  }
  json_member_number(v, "greedy_std", &s.greedy_std);
  if (const JsonValue* f = json_member(v, "finished"); f != nullptr && f->kind == JsonKind::kBool) {
    s.finished = f->boolean;
    s.has_finished = true;
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool parse_run_file_name(const std::string& file_name, std::string* agent, unsigned* seed,
                         RunFileKind* kind) {
  std::string stem;
  RunFileKind k = RunFileKind::kEpisodes;
  if (ends_with(file_name, "-decisions.csv")) {
    stem = file_name.substr(0, file_name.size() - 14);
    k = RunFileKind::kDecisions;
  } else if (ends_with(file_name, "-run.json")) {
    stem = file_name.substr(0, file_name.size() - 9);
    k = RunFileKind::kRunJson;
  } else if (ends_with(file_name, ".csv")) {
    stem = file_name.substr(0, file_name.size() - 4);
  } else {
    return false;
  }
  const std::size_t at = stem.rfind("-seed");
  if (at == std::string::npos || at == 0) return false;
  unsigned s = 0;
  // Only the canonical spelling run_stem() writes: "seed01" would name a
  // file read_run() could never open.
  if (!to_unsigned(stem.substr(at + 5), &s) || stem.substr(at + 5) != std::to_string(s)) return false;
  *agent = stem.substr(0, at);
  *seed = s;
  *kind = k;
  return true;
}

std::string run_arch_name(const std::string& layers, const std::string& units,
                          const std::string& activation) {
  const std::string act = activation == "leaky_relu" ? std::string("lrelu") : activation;
  return layers + "x" + units + "-" + act;
}

RunData read_run(const std::string& dir, const std::string& agent, unsigned seed) {
  RunData run;
  run.agent = agent;
  run.seed = seed;
  const std::string stem = run_stem(agent, seed);
  read_episodes(episodes_csv_path(dir, stem), stem + ".csv", &run);
  read_decisions(decisions_csv_path(dir, stem), stem + "-decisions.csv", &run);
  read_run_json(run_json_path(dir, stem), stem + "-run.json", &run);
  return run;
}

bool read_runs(const std::string& dir, std::vector<RunData>* runs, std::string* error) {
  // Joined as std::filesystem's operator/ would, for the same error text.
  const std::string runs_dir = dir.empty() || dir.back() == '/' ? dir + "runs" : dir + "/runs";
  std::vector<std::string> names;
  std::string why;
  if (!nasdqn_host::list_files(runs_dir, &names, &why)) {
    if (error != nullptr) *error = why;
    return false;
  }
  // A map gives the (agent, seed) order and merges the three files of a run.
  std::map<std::pair<std::string, unsigned>, bool> found;
  for (const std::string& name : names) {
    std::string agent;
    unsigned seed = 0;
    RunFileKind kind = RunFileKind::kEpisodes;
    if (parse_run_file_name(name, &agent, &seed, &kind)) found[{agent, seed}] = true;
  }
  runs->clear();
  for (const auto& entry : found) runs->push_back(read_run(dir, entry.first.first, entry.first.second));
  return true;
}

bool read_config_params(const std::string& dir, std::vector<std::pair<std::string, std::string>>* params,
                        std::string* error) {
  params->clear();
  std::string text;
  if (!nasdqn_host::read_file(dir + "/config.json", &text)) return true;
  JsonValue v;
  std::string why;
  if (!parse_json(text, &v, &why)) {
    if (error != nullptr) *error = "config.json: " + why;
    return false;
  }
  if (v.kind != JsonKind::kObject) {
    if (error != nullptr) *error = "config.json: not a JSON object";
    return false;
  }
  for (const auto& m : v.members) params->emplace_back(m.first, json_display_text(m.second));
  return true;
}

}  // namespace nasdqn_app
