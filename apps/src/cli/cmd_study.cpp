// `nasdqn study`: a grid of scenario x agent x seed through the
// same runs as `nasdqn run`, one run directory per scenario, all runs on one
// scheduler (longest first across the whole grid), then the reports.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "common/param_table.h"
#include "cli/run_setup.h"
#include "common/text_parse.h"
#include "host/host.h"
#include "report/combine.h"
#include "report/kept_summaries.h"
#include "report/report.h"
#include "report/run_reader.h"
#include "report/study.h"
#include "common/run_files.h"
#include "run/scenarios.h"

namespace nasdqn_app {
namespace {

const char* const kStudyHelp =
    "usage: nasdqn study [--scenarios LIST] [--agents LIST] [--seeds N | a,b,c]\n"
    "                    [--episodes N] [--interval M] [--set name=value ...] [--jobs N]\n"
    "                    [--out DIR] [--checkpoint-every N] [--resume] [--force] [--print-jobs]\n"
    "\n"
    "Runs every scenario x agent x seed, one run directory per scenario\n"
    "(DIR/<scenario>/, as `nasdqn run` writes), then each scenario's report.\n"
    "  --scenarios LIST  comma list of balance, recover, swingup, cartpole, mountaincar, acrobot\n"
    "                    (default balance):\n"
    "                    balance  starts within 0.1 rad and 0.1 rad/s of upright (the paper's)\n"
    "                    recover  starts within 0.5 rad and 0.5 rad/s: let it swing, then catch it\n"
    "                    swingup  theta0 anywhere on the circle, omega0 within 0.1 rad/s\n"
    "                    cartpole CartPole-v1 (Gymnasium's rules) with the SGD settings it needs\n"
    "                    mountaincar MountainCar-v0 (Gymnasium's rules), rl-baselines3-zoo's settings\n"
    "                    acrobot  Acrobot-v1 (Gymnasium's rules), rl-baselines3-zoo's settings\n"
    "  --agents LIST     as for `nasdqn run` (default nas,random,nas-fp,random-fp,small,medium,large)\n"
    "  --seeds N|LIST    N means seeds 1..N (default 10)\n"
    "  --episodes N      episodes per run (default 2000)\n"
    "  --interval M      episodes between architecture updates (default 200)\n"
    "  --set k=v         any library parameter but env.init_theta/env.init_omega and plant,\n"
    "                    which the scenario sets (see `nasdqn params`); applied after the\n"
    "                    scenario's own settings\n"
    "  --jobs N          worker threads (default: all cores); longest runs first\n"
    "  --out DIR         the study's directory (default study)\n"
    "  --checkpoint-every N, --force as for `nasdqn run`\n"
    "  --resume          continue an interrupted study (give the same options)\n"
    "  --print-jobs      print one `nasdqn train ...` line per run instead, for GNU\n"
    "                    parallel or a Slurm array; then `nasdqn report DIR/<scenario>`\n"
    "\n"
    "New agents join a scenario folder that holds only config.json + summary.json\n"
    "(the committed reference study, a scenario copied in): their runs go to its\n"
    "runs/, its config.json becomes theirs, and its report combines both, provided\n"
    "the parameters differ only in agents, seeds and grow.*, deploy.*, race.*, select.*\n";

struct StudyOptions {
  ExperimentOptions base;            // agents, seeds, episodes, interval, --set, out
  RunOptions run;
  std::vector<std::string> scenarios = {"balance"};
  std::vector<std::string> sets;     // --set as given, for --print-jobs
  bool print_jobs = false;
};

int parse(Args& args, StudyOptions* s, bool* help) {
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(kStudyHelp, stdout);
      *help = true;
      return kExitOk;
    }
    std::string v, error;
    bool missing = false, handled = false;
    if (args.option("--scenarios", &v, &missing)) {
      if (missing || !split_list(v, &s->scenarios)) return usage_error("study", "--scenarios needs a comma list");
      for (const std::string& name : s->scenarios) {
        if (find_scenario(name) == nullptr) {
          return usage_error("study", "unknown scenario '" + name + "' (" + scenario_names() + ")");
        }
      }
      continue;
    }
    if (args.flag("--print-jobs")) {
      s->print_jobs = true;
      continue;
    }
    if (args.option("--set", &v, &missing)) {
      if (missing) return usage_error("study", "--set needs name=value");
      const std::string name = v.substr(0, v.find('='));
      if (name == "env.init_theta" || name == "env.init_omega" || name == "plant") {
        return usage_error("study", name + " is set by each scenario (see --scenarios)");
      }
      if (!apply_set_arg(s->base.base, v, &error)) return usage_error("study", error);
      s->sets.push_back(v);
      continue;
    }
    if (!parse_run_option(args, &s->run, &handled, &error)) return usage_error("study", error);
    if (handled) continue;
    if (!parse_experiment_option(args, &s->base, &handled, &error)) return usage_error("study", error);
    if (!handled) return usage_error("study", "unknown option '" + args.peek() + "' (see nasdqn study --help)");
  }
  return kExitOk;
}

// One scenario's experiment: the study's options on that scenario, its
// settings first and the study's --set after them.
ExperimentOptions scenario_options(const StudyOptions& s, const Scenario& scenario) {
  ExperimentOptions o = s.base;
  std::string ignored;  // every assignment was accepted once already
  apply_scenario(scenario, &o.base, &ignored);
  for (const std::string& kv : s.sets) apply_set_arg(o.base, kv, &ignored);
  o.out_dir = s.base.out_dir + "/" + scenario.name;
  return o;
}

// A shell word: quoted unless it is plain.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,/=+:") ==
                        std::string::npos) {
    return w;
  }
  std::string q = "'";
  for (const char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void print_jobs(const StudyOptions& s) {
  for (const std::string& name : s.scenarios) {
    const Scenario& scenario = *find_scenario(name);
    const ExperimentOptions o = scenario_options(s, scenario);
    for (const std::string& agent : o.agents) {
      for (std::uint64_t seed : o.seeds) {
        std::string line = "nasdqn train --agent " + agent + " --seed " + std::to_string(seed) + " --episodes " +
                           std::to_string(o.base.total_episodes) + " --interval " +
                           std::to_string(o.base.interval_episodes);
        for (const std::string& kv : scenario.settings) line += " --set " + shell_word(kv);
        for (const std::string& kv : s.sets) line += " --set " + shell_word(kv);
        line += " --checkpoint-every " + std::to_string(s.run.checkpoint_every) + " --out " + shell_word(o.out_dir) +
                " --resume";
        std::printf("%s\n", line.c_str());
      }
    }
  }
}

// A scenario folder that holds summaries and no run files: a committed
// reference study, or a scenario copied in as config.json + summary.json.
bool holds_only_summaries(const std::string& dir) {
  std::vector<std::string> files;
  std::string ignored;
  if (nasdqn_host::path_exists(dir + "/runs") && (!nasdqn_host::list_files(dir + "/runs", &files, &ignored) ||
                                                  !files.empty())) {
    return false;
  }
  return nasdqn_host::path_exists(dir + "/summary.json");
}

// config.json of one scenario, checked before anything is written: *write
// when it is absent or is to be replaced. When present (a study resumed or
// extended) it must hold the same parameters, with one exception: new
// agents may join a folder that holds only summaries (combine.h). Their
// parameters must then agree with the configuration summary.json records
// but for agents, seeds and the new agents' own parameters, and config.json
// becomes this study's, the configuration of the runs it is about to write;
// the summaries keep theirs in summary.json, and the scenario's report
// combines the two.
bool check_scenario_config(const ExperimentOptions& o, bool force, bool* write, std::string* error) {
  const std::string path = o.out_dir + "/config.json";
  const std::string mine = config_json(o);
  std::string existing;
  *write = false;
  const nasdqn_host::ReadResult read = nasdqn_host::read_file(path, &existing, error);
  if (read == nasdqn_host::ReadResult::kFailed) return false;
  if (read == nasdqn_host::ReadResult::kRead && existing == mine) return true;
  *write = true;
  if (read == nasdqn_host::ReadResult::kMissing || force) return true;
  if (!holds_only_summaries(o.out_dir)) {
    *error = path + " holds other parameters than this study's (give the same options, or --force)";
    return false;
  }
  ConfigMembers summaries, runs;
  if (!read_summary_config(o.out_dir, &summaries, error)) return false;
  if (!parse_config_text(mine, "config.json", &runs, nullptr, error)) return false;
  if (const std::string conflict = config_conflict(runs, summaries, "this study"); !conflict.empty()) {
    *error = o.out_dir + ": " + conflict +
             "; new runs join these summaries only when agents, seeds and grow.*, deploy.*, race.*, select.* "
             "are all that differ";
    return false;
  }
  return true;
}

}  // namespace

int cmd_study(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  StudyOptions s;
  s.base.out_dir = "study";
  s.base.agents = {"nas", "random", "nas-fp", "random-fp", "small", "medium", "large"};
  s.base.seeds.clear();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) s.base.seeds.push_back(seed);
  bool help = false;
  const int rc = parse(args, &s, &help);
  if (rc != kExitOk || help) return rc;

  // Every configuration of the grid is checked before anything is written.
  for (const std::string& name : s.scenarios) {
    const ExperimentOptions o = scenario_options(s, *find_scenario(name));
    for (const std::string& agent : o.agents) {
      const nasdqn::Status st = nasdqn::trainer_config_validate(run_config(o.base, agent, 1));
      if (!st.ok()) return usage_error("study", std::string("invalid configuration: ") + st.message);
    }
  }
  if (s.print_jobs) {
    print_jobs(s);
    return kExitOk;
  }

  nasdqn_host::install_stop_handlers();
  std::vector<RunSpec> specs;
  std::vector<nasdqn_host::FileLock> locks;
  std::vector<ExperimentOptions> per_scenario;
  std::vector<bool> write_config;
  // Every scenario's config.json is checked before any is written.
  for (const std::string& name : s.scenarios) {
    per_scenario.push_back(scenario_options(s, *find_scenario(name)));
    bool write = false;
    std::string error;
    if (!check_scenario_config(per_scenario.back(), per_scenario.back().force, &write, &error)) {
      return usage_error("study", error);
    }
    write_config.push_back(write);
  }
  for (std::size_t k = 0; k < per_scenario.size(); ++k) {
    ExperimentOptions& o = per_scenario[k];
    std::vector<RunSpec> mine;
    std::vector<nasdqn_host::FileLock> my_locks;
    const int prepared = prepare_runs("study", o, s.run, &mine, &my_locks);
    if (prepared != kExitOk) return prepared;
    std::string error;
    if (write_config[k] && !nasdqn_host::write_file_atomic(o.out_dir + "/config.json", config_json(o), &error)) {
      return usage_error("study", error);
    }
    specs.insert(specs.end(), mine.begin(), mine.end());
    for (nasdqn_host::FileLock& l : my_locks) locks.push_back(std::move(l));
  }

  const unsigned jobs = s.base.jobs == 0 ? nasdqn_host::hardware_threads() : s.base.jobs;
  ProgressBoard progress;
  const ScheduleResult schedule = run_all(specs, jobs, &progress);
  const int outcome = report_schedule("study", schedule, s.base.out_dir, " (and the same options)");
  // Runs that diverged stop the exit status, not the reports: they say
  // which runs diverged, beside the others' numbers.
  const bool diverged_only = schedule.all_ok && !schedule.interrupted && !schedule.diverged.empty();
  if (outcome != kExitOk && !diverged_only) return outcome;
  for (const ExperimentOptions& o : per_scenario) {
    std::string error;
    if (!build_report(o.out_dir, &error)) {
      std::fprintf(stderr, "nasdqn study: report of %s failed: %s\n", o.out_dir.c_str(), error.c_str());
      return kExitFailure;
    }
    std::fprintf(stderr, "nasdqn study: report written to %s/report.html\n", o.out_dir.c_str());
  }
  // Every scenario the study directory holds, not only this invocation's:
  // a study may be run a scenario (or an agent set) at a time.
  std::vector<std::string> present;
  for (const Scenario& scenario : scenarios()) {
    if (study_scenario_present(s.base.out_dir, scenario.name)) present.push_back(scenario.name);
  }
  std::string error;
  if (!build_study_report(s.base.out_dir, present, &error)) {
    std::fprintf(stderr, "nasdqn study: study report failed: %s\n", error.c_str());
    return kExitFailure;
  }
  std::fprintf(stderr, "nasdqn study: study report written to %s/study.html\n", s.base.out_dir.c_str());
  return outcome;
}

}  // namespace nasdqn_app
