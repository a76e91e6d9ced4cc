// The disk side of the run readers: which files make up a run, read through
// the host seam and handed to the text parsers (run_parse_csv.cpp,
// run_parse_json.cpp, run_consistency.cpp).
#include "report/run_reader.h"

#include <map>

#include "common/path_join.h"
#include "common/run_files.h"
#include "host/host.h"
#include "report/text_fields.h"

namespace nasdqn_app {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The file's text when it was read whole. A missing file is not a problem
// (the report says which files a run lacks); one that exists but cannot be
// read is a warning with the reason, and what was read of it is not used.
// A file that exists but cannot be read (EIO, permissions) is the run's
// read_error, not a missing file: a report without it would look complete.
bool read_text(const std::string& path, std::string* text, RunData* run) {
  std::string why;
  const nasdqn_host::ReadResult r = nasdqn_host::read_file(path, text, &why);
  if (r == nasdqn_host::ReadResult::kFailed) {
    run->warnings.push_back(why + "; the file is ignored");
    if (run->read_error.empty()) run->read_error = why;
  }
  return r == nasdqn_host::ReadResult::kRead;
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
  unsigned long long s = 0;
  // Only the canonical spelling run_stem() writes: "seed01" would name a
  // file read_run() could never open.
  if (!parse_whole_text(stem.substr(at + 5), 999999999ull, &s)) return false;
  *agent = stem.substr(0, at);
  *seed = static_cast<unsigned>(s);
  *kind = k;
  return true;
}

RunData read_run(const std::string& dir, const std::string& agent, unsigned seed) {
  RunData run;
  run.agent = agent;
  run.seed = seed;
  const std::string stem = run_stem(agent, seed);
  // A file not read leaves its has_* false; the report says so for each.
  std::string text;
  if (read_text(episodes_csv_path(dir, stem), &text, &run)) parse_episodes_text(text, stem + ".csv", &run);
  if (read_text(decisions_csv_path(dir, stem), &text, &run)) {
    parse_decisions_text(text, stem + "-decisions.csv", &run);
  }
  if (read_text(run_json_path(dir, stem), &text, &run)) parse_run_json_text(text, stem + "-run.json", &run);
  check_run_consistency(&run);
  return run;
}

bool read_runs(const std::string& dir, std::vector<RunData>* runs, std::string* error) {
  const std::string runs_dir = joined_path(dir, "runs");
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
  for (const auto& entry : found) {
    runs->push_back(read_run(dir, entry.first.first, entry.first.second));
    if (!runs->back().read_error.empty()) {
      if (error != nullptr) *error = runs->back().read_error;
      return false;
    }
  }
  return true;
}

bool read_config_params(const std::string& dir, std::vector<std::pair<std::string, std::string>>* params,
                        std::string* error, std::vector<std::string>* warnings) {
  params->clear();
  std::string text, why;
  // Unreadable is not missing: --resume must not go on with the defaults.
  switch (nasdqn_host::read_file(dir + "/config.json", &text, &why)) {
    case nasdqn_host::ReadResult::kMissing: return true;
    case nasdqn_host::ReadResult::kFailed:
      if (error != nullptr) *error = why;
      return false;
    case nasdqn_host::ReadResult::kRead: break;
  }
  return parse_config_text(text, "config.json", params, warnings, error);
}

}  // namespace nasdqn_app
