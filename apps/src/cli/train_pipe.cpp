#include "cli/train_pipe.h"

#include <cstdio>
#include <string>
#include <vector>

#include "common/param_table.h"
#include "host/host.h"
#include "run/plant_pipe.h"
#include "run/run_one.h"

namespace nasdqn_app {

int train_over_pipe(ExperimentOptions& o, const RunOptions& ro, bool with_q) {
  const std::string command = "train";
  PlantPipe pipe;
  pipe.with_q = with_q;
  std::vector<std::string> settings;
  if (!read_plant_header(pipe, &settings)) return usage_error(command, pipe.error);
  std::string error;
  for (const std::string& kv : settings) {
    if (!apply_set_arg(o.base, kv, &error)) return usage_error(command, "plant header: " + error);
  }
  const nasdqn::Status plant = nasdqn::plant_validate(o.base.plant);
  if (!plant.ok()) return usage_error(command, std::string("plant header: ") + plant.message);
  pipe.plant = o.base.plant.external;

  nasdqn_host::install_stop_handlers();
  nasdqn_host::ignore_broken_pipe();
  std::vector<RunSpec> specs;
  std::vector<nasdqn_host::FileLock> locks;
  const int rc = prepare_runs(command, o, ro, &specs, &locks);
  if (rc != kExitOk) return rc;
  if (!share_config(o, &error)) return usage_error(command, error);
  RunSpec& spec = specs.front();
  spec.pipe = &pipe;
  const RunResult r = execute_run(spec, nullptr);
  const std::string resume = "nasdqn train --plant stdio --resume --out " + o.out_dir +
                             " (and the same --agent/--seed/--set options)";
  if (r.bad_input) {
    pipe_finish(pipe, "stop");
    return usage_error(command, r.error + " (the last checkpoint is intact)");
  }
  if (!r.ok) {
    pipe_finish(pipe, "stop");
    std::fprintf(stderr, "nasdqn train: %s\nnasdqn train: stopped; continue with %s\n", r.error.c_str(), resume.c_str());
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
