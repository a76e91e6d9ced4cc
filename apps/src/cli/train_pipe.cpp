#include "cli/train_pipe.h"

#include <cstdio>
#include <string>
#include <vector>

#include "common/param_table.h"
#include "host/host.h"
#include "run/plant_pipe.h"
#include "run/run_one.h"

namespace nasdqn_app {

int train_over_pipe(ExperimentOptions& o, const RunOptions& given, bool with_q) {
  const std::string command = "train";
  PlantPipe pipe;
  pipe.with_q = with_q;
  nasdqn_host::ignore_broken_pipe();
  // Every refusal answers the plant's header with "stop" before its line.
  const auto refuse = [&](const std::string& why) {
    pipe_finish(pipe, "stop");
    return usage_error(command, why);
  };
  std::vector<std::string> settings;
  if (!read_plant_header(pipe, &settings)) {
    if (pipe.ended) return usage_error(command, pipe.error);
    return refuse(pipe.error);
  }
  std::string error;
  for (const std::string& kv : settings) {
    if (!apply_set_arg(o.base, kv, &error)) return refuse("plant header: " + error);
  }
  const nasdqn::Status plant = nasdqn::plant_validate(o.base.plant);
  if (!plant.ok()) return refuse(std::string("plant header: ") + plant.message);
  pipe.plant = o.base.plant.external;

  nasdqn_host::install_stop_handlers();
  RunOptions ro = given;
  ro.plant_over_pipe = true;
  std::vector<RunSpec> specs;
  std::vector<nasdqn_host::FileLock> locks;
  const int rc = prepare_runs(command, o, ro, &specs, &locks);
  if (rc != kExitOk) {
    pipe_finish(pipe, "stop");
    return rc;
  }
  if (!share_config(o, &error)) return refuse(error);
  RunSpec& spec = specs.front();
  spec.pipe = &pipe;
  const RunResult r = execute_run(spec, nullptr);
  const std::string resume = "nasdqn train --plant stdio --resume --out " + o.out_dir +
                             " (and the same --agent/--seed/--set options)";
  // A broken line, in training or in the final evaluation: one line, exit 2.
  if (pipe.bad_line) return refuse(pipe.error + " (the last checkpoint is intact)");
  if (!r.ok && pipe.ended) {
    // The pipe ended in the final evaluation: the training is checkpointed.
    std::fprintf(stderr, "nasdqn train: %s: the training is checkpointed; continue with %s\n", pipe.error.c_str(),
                 resume.c_str());
    return nasdqn_host::stop_requested() ? kExitFailure : kExitOk;
  }
  if (!r.ok) {
    pipe_finish(pipe, "stop");
    std::fprintf(stderr, "nasdqn train: %s; stopped; continue with %s\n", r.error.c_str(), resume.c_str());
    return kExitFailure;
  }
  if (r.diverged) {
    pipe_finish(pipe, "stop");
    std::fprintf(stderr, "nasdqn train: %s\n", r.divergence_line.c_str());
    return kExitFailure;
  }
  const std::string kept = r.mid_episode ? "inside an episode: the last periodic checkpoint stands"
                                         : "after episode " + std::to_string(r.episodes_done) + ", checkpointed";
  if (r.end_of_input) {
    std::fprintf(stderr, "nasdqn train: end of input %s; continue with %s\n", kept.c_str(), resume.c_str());
    return kExitOk;
  }
  if (r.interrupted) {
    pipe_finish(pipe, "stop");
    std::fprintf(stderr, "nasdqn train: interrupted %s; continue with %s\n", kept.c_str(), resume.c_str());
    return kExitFailure;
  }
  pipe_finish(pipe, "done");
  return kExitOk;
}

}  // namespace nasdqn_app
