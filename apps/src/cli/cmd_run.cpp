// `nasdqn run` and `nasdqn train`: the paper's protocol, or one run of it.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "host/host.h"
#include "common/param_table.h"
#include "cli/run_setup.h"
#include "cli/train_pipe.h"
#include "report/report.h"
#include "report/run_reader.h"
#include "common/run_files.h"
#include "run/scheduler.h"
#include "run/switch_summary.h"
#include "common/text_parse.h"

namespace nasdqn_app {
namespace {

const char* const kRunHelp =
    "usage: nasdqn run [--agents LIST] [--seeds N | a,b,c] [--episodes N] [--interval M]\n"
    "                  [--jobs N] [--out DIR] [--set name=value ...] [--force]\n"
    "\n"
    "Runs the paper's protocol: every agent x every seed, then writes the report.\n"
    "  --agents LIST   comma list of nas,random,small,medium,large (default: these five,\n"
    "                  the paper's), and nas-fp,random-fp: NAS-DQN and Random-NAS whose\n"
    "                  switches keep what was learned (transfer.mode=preserve+distill),\n"
    "                  grow (nasdqn/grow.h), race and random-race (nasdqn/race.h)\n"
    "  --seeds N|LIST  N means seeds 1..N; or an explicit list (default 3)\n"
    "  --episodes N    episodes per run (default 2000)\n"
    "  --interval M    episodes between architecture updates (default 200)\n"
    "  --jobs N        worker threads (default: all cores); longest runs start first\n"
    "  --out DIR       output directory (default results)\n"
    "  --set k=v       any library parameter (see `nasdqn params`)\n"
    "  --force         overwrite existing run files in DIR\n"
    "  --checkpoint-every N  checkpoint each run every N episodes (default 50; 0: only\n"
    "                  when interrupted). SIGINT/SIGTERM finish the current step, write\n"
    "                  checkpoints and exit; continue with --resume.\n"
    "  --resume        continue the unfinished runs in --out DIR from their checkpoints,\n"
    "                  with the parameters stored in DIR/config.json (other options, if\n"
    "                  given, must equal them); finished runs are left alone. Safe after\n"
    "                  any stop, kill -9 and power loss included (apps/README.md,\n"
    "                  \"What survives what\")\n"
    "Writes DIR/config.json, DIR/runs/*, DIR/summary.{csv,md,json}, DIR/figures/*.svg,\n"
    "DIR/report.html.\n";

const char* const kTrainHelp =
    "usage: nasdqn train --agent NAME --seed K [--episodes N] [--interval M] --out DIR\n"
    "                    [--set name=value ...] [--force] [--checkpoint-every N] [--resume]\n"
    "                    [--plant stdio [--q]]\n"
    "\n"
    "Agents as for `nasdqn run --agents`.\n"
    "Exactly one run: the unit a cluster job executes. Many train jobs of one sweep\n"
    "may share DIR; they must agree on DIR/config.json. `nasdqn report DIR` then\n"
    "builds the summary from whatever runs are there.\n"
    "  --plant stdio   the plant is the program on the other end of standard input\n"
    "                  and output: its first line declares it (plant observations=N\n"
    "                  actions=A low=.. high=.. reward_min=.. reward_max=..\n"
    "                  horizon=H [probe_low=.. probe_high=.. safe_action=S]), then\n"
    "                  'reset <obs>' and 'step <reward> <terminated> <truncated> <obs>'\n"
    "                  lines, each answered with one line (action <a>, end, evaluate,\n"
    "                  done, stop). Agents nas, random, nas-fp, random-fp and the fixed\n"
    "                  networks (grow and race need a simulator). See apps/README.md.\n"
    "  --q             answers carry the Q-values: action <a> q <q0> <q1> ...\n";

int execute(const std::string& command, ExperimentOptions& o, const RunOptions& ro, bool shared_dir) {
  nasdqn_host::install_stop_handlers();
  std::vector<RunSpec> specs;
  std::vector<nasdqn_host::FileLock> locks;
  const int rc = prepare_runs(command, o, ro, &specs, &locks);
  if (rc != kExitOk) return rc;

  const std::string config_path = o.out_dir + "/config.json";
  std::string error;
  if (shared_dir) {
    if (!share_config(o, &error)) return usage_error(command, error);
  } else if ((!ro.resume || !nasdqn_host::path_exists(config_path)) &&
             !nasdqn_host::write_file_atomic(config_path, config_json(o), &error)) {
    return usage_error(command, error);
  }

  const unsigned jobs = o.jobs == 0 ? nasdqn_host::hardware_threads() : o.jobs;
  ProgressBoard progress;
  const ScheduleResult schedule = run_all(specs, jobs, &progress);
  const int outcome = report_schedule(command, schedule, o.out_dir,
                                      shared_dir ? " (and the same --agent/--seed/--set options)" : "");
  // Runs that diverged stop the exit status, not the report of the others.
  const bool diverged_only = schedule.all_ok && !schedule.interrupted && !schedule.diverged.empty();
  if (outcome != kExitOk && (shared_dir || !diverged_only)) return outcome;
  if (shared_dir) {
    // One run: what each of its switches kept and cost (the full report's
    // "Cost of a switch" table is per agent; this is the run's own record).
    for (const RunSpec& s : specs) {
      const RunData run = read_run(o.out_dir, s.agent, static_cast<unsigned>(s.seed));
      if (!run.read_error.empty()) {
        std::fprintf(stderr, "nasdqn %s: cannot summarise the switches: %s\n", command.c_str(),
                     run.read_error.c_str());
        return kExitFailure;
      }
      const std::string text = switch_summary_text(run);
      if (!text.empty()) std::fprintf(stderr, "switches of %s seed %llu:\n%s", s.agent.c_str(),
                                      static_cast<unsigned long long>(s.seed), text.c_str());
    }
  } else {
    if (!build_report(o.out_dir, &error)) {
      std::fprintf(stderr, "nasdqn %s: report failed: %s\n", command.c_str(), error.c_str());
      return kExitFailure;
    }
    std::fprintf(stderr, "nasdqn %s: report written to %s/report.html\n", command.c_str(), o.out_dir.c_str());
  }
  return outcome;
}

// --resume: agents, seeds and every parameter from DIR/config.json.
int load_saved_options(ExperimentOptions& o) {
  std::vector<std::pair<std::string, std::string>> params;
  std::string error;
  if (!read_config_params(o.out_dir, &params, &error)) return usage_error("run", error);
  for (const auto& kv : params) {
    bool handled = true;
    if (kv.first == "agents") {
      if (!split_list(kv.second, &o.agents)) return usage_error("run", "config.json: malformed agents");
    } else if (kv.first == "seeds") {
      // Stored as the explicit list of seeds ("1,2,3"; one seed is "7").
      std::vector<std::string> items;
      if (!split_list(kv.second, &items)) return usage_error("run", "config.json: malformed seeds");
      o.seeds.clear();
      for (const std::string& item : items) {
        std::uint64_t seed = 0;
        if (!parse_u64(item, &seed)) return usage_error("run", "config.json: malformed seeds");
        o.seeds.push_back(seed);
      }
    } else if (!set_param(o.base, kv.first, kv.second, &error)) {
      handled = false;
    }
    if (!handled) return usage_error("run", "config.json: " + error);
  }
  return kExitOk;
}

}  // namespace

int cmd_run(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  ExperimentOptions o;
  o.agents = {"nas", "random", "small", "medium", "large"};
  o.seeds = {1, 2, 3};
  RunOptions ro;
  bool shaped = false;  // an option that --resume takes from config.json instead
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(kRunHelp, stdout);
      return kExitOk;
    }
    bool handled = false;
    std::string error;
    const std::string item = args.peek();
    if (!parse_run_option(args, &ro, &handled, &error)) return usage_error("run", error);
    if (handled) continue;
    if (!parse_experiment_option(args, &o, &handled, &error)) return usage_error("run", error);
    if (!handled) return usage_error("run", "unknown option '" + args.peek() + "' (see nasdqn run --help)");
    shaped = shaped || (item.rfind("--out", 0) != 0 && item.rfind("--jobs", 0) != 0 && item != "--force");
  }
  if (ro.resume) {
    // The parameters come from DIR/config.json. The original command line
    // plus --resume works too: its options must equal the stored ones, and
    // when a run was killed before config.json existed nothing had started,
    // so it simply starts.
    const ExperimentOptions given = o;
    if (nasdqn_host::path_exists(o.out_dir + "/config.json")) {
      const int rc = load_saved_options(o);
      if (rc != kExitOk) return rc;
      if (shaped && config_json(given) != config_json(o)) {
        return usage_error("run", "the options given differ from " + o.out_dir +
                                      "/config.json; give only --out and --jobs, or the run's own options");
      }
    } else if (!shaped) {
      return usage_error("run", "nothing to resume: " + o.out_dir + "/config.json does not exist");
    }
  }
  return execute("run", o, ro, false);
}

int cmd_train(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  ExperimentOptions o;
  o.out_dir.clear();
  o.jobs = 1;
  RunOptions ro;
  std::string plant;
  bool with_q = false;
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(kTrainHelp, stdout);
      return kExitOk;
    }
    std::string value;
    bool missing = false;
    if (args.option("--plant", &value, &missing)) {
      if (missing || value != "stdio") return usage_error("train", "--plant takes stdio (the plant over a pipe)");
      plant = value;
      continue;
    }
    if (args.flag("--q")) {
      with_q = true;
      continue;
    }
    bool handled = false;
    std::string error;
    if (!parse_run_option(args, &ro, &handled, &error)) return usage_error("train", error);
    if (handled) continue;
    if (!parse_experiment_option(args, &o, &handled, &error)) return usage_error("train", error);
    if (!handled) return usage_error("train", "unknown option '" + args.peek() + "' (see nasdqn train --help)");
  }
  if (o.agents.size() != 1) return usage_error("train", "--agent NAME is required (exactly one agent)");
  if (o.seeds.size() != 1) return usage_error("train", "--seed K is required (exactly one seed)");
  if (o.out_dir.empty()) return usage_error("train", "--out DIR is required");
  if (with_q && plant.empty()) return usage_error("train", "--q is for --plant stdio");
  if (!plant.empty()) return train_over_pipe(o, ro, with_q);
  return execute("train", o, ro, true);
}

}  // namespace nasdqn_app
