#include "cli/run_setup.h"

#include <cstdio>

#include "common/run_files.h"
#include "run/run_resume.h"

namespace nasdqn_app {

bool parse_run_option(Args& args, RunOptions* r, bool* handled, std::string* error) {
  std::string v;
  bool missing = false;
  *handled = true;
  if (args.option("--checkpoint-every", &v, &missing)) {
    if (missing) {
      *error = "--checkpoint-every needs a value";
      return false;
    }
    if (v == "0") {
      r->checkpoint_every = 0;
      return true;
    }
    return parse_count("--checkpoint-every", v, &r->checkpoint_every, error);
  }
  if (args.flag("--resume")) {
    r->resume = true;
    return true;
  }
  *handled = false;
  return true;
}

// The locks come first, so that the checks after them see files no other
// live process is writing.
int prepare_runs(const std::string& command, ExperimentOptions& o, const RunOptions& ro, std::vector<RunSpec>* specs,
                 std::vector<nasdqn_host::FileLock>* locks) {
  for (const std::string& agent : o.agents) {
    for (std::uint64_t seed : o.seeds) {
      RunSpec s;
      s.agent = agent;
      s.seed = seed;
      s.config = run_config(o.base, agent, seed);
      s.out_dir = o.out_dir;
      s.checkpoint_every = ro.checkpoint_every;
      s.resume = ro.resume;
      const nasdqn::Status st = nasdqn::trainer_config_validate(s.config);
      if (!st.ok()) return usage_error(command, std::string("invalid configuration: ") + st.message);
      if (!nasdqn::plant_simulated(s.config.plant) && !ro.plant_over_pipe) {
        return usage_error(command, "plant=external is a plant outside the library, which only that plant can step: "
                                    "train it with nasdqn train --plant stdio");
      }
      specs->push_back(s);
    }
  }
  if (nasdqn_host::path_exists(o.out_dir) && !nasdqn_host::is_writable_dir(o.out_dir)) {
    return usage_error(command, "output directory " + o.out_dir + " is not a writable directory");
  }
  std::string error;
  if (!nasdqn_host::make_dirs(o.out_dir + "/runs", &error) ||
      !nasdqn_host::make_dirs(o.out_dir + "/checkpoints", &error)) {
    return usage_error(command, error);
  }
  locks->resize(specs->size());
  for (std::size_t k = 0; k < specs->size(); ++k) {
    const RunSpec& s = (*specs)[k];
    if (!lock_run(o.out_dir, s.agent, s.seed, &(*locks)[k], &error)) return usage_error(command, error);
    if (ro.resume) {
      ResumeKind kind;
      if (!check_resumable(s, &kind, &error)) return usage_error(command, error);
    } else if (!o.force && run_outputs_exist(o.out_dir, s.agent, s.seed)) {
      return usage_error(command, "run files for " + run_stem(s.agent, static_cast<unsigned>(s.seed)) +
                                      " already exist in " + o.out_dir + "/runs (use --force to overwrite)");
    }
  }
  return kExitOk;
}

bool share_config(const ExperimentOptions& o, std::string* error) {
  const std::string config_path = o.out_dir + "/config.json";
  ExperimentOptions probe = o;
  probe.agents.clear();
  probe.seeds.clear();
  const std::string mine = config_json(probe);
  switch (nasdqn_host::create_file_once(config_path, mine, error)) {
    case nasdqn_host::CreateResult::kCreated:
      return true;
    case nasdqn_host::CreateResult::kFailed:
      return false;
    case nasdqn_host::CreateResult::kExisted:
      break;
  }
  std::string existing;
  if (nasdqn_host::read_file(config_path, &existing, error) != nasdqn_host::ReadResult::kRead) return false;
  if (existing != mine && !o.force) {
    *error = config_path + " holds other parameters than this job's (use --force)";
    return false;
  }
  return true;
}

int report_schedule(const std::string& command, const ScheduleResult& r, const std::string& out_dir,
                    const std::string& resume_hint) {
  for (const std::string& e : r.errors) std::fprintf(stderr, "nasdqn %s: %s\n", command.c_str(), e.c_str());
  for (const std::string& d : r.diverged) std::fprintf(stderr, "nasdqn %s: %s\n", command.c_str(), d.c_str());
  if (!r.all_ok) {
    std::fprintf(stderr,
                 "nasdqn %s: stopped; the last checkpoints and the rows they cover are intact. After fixing "
                 "the cause, continue with: nasdqn %s --resume --out %s%s\n",
                 command.c_str(), command.c_str(), out_dir.c_str(), resume_hint.c_str());
    return kExitFailure;
  }
  // A diverged run is no failure to resume from: its line says what to do.
  if (!r.diverged.empty()) return kExitFailure;
  if (r.interrupted) {
    std::fprintf(stderr,
                 "nasdqn %s: interrupted; every run's state is checkpointed in %s/checkpoints.\n"
                 "Continue with: nasdqn %s --resume --out %s%s\n",
                 command.c_str(), out_dir.c_str(), command.c_str(), out_dir.c_str(), resume_hint.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace nasdqn_app
