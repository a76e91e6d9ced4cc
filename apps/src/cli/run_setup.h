// What `run`, `train` and `study` share between parsing their options and
// running: the options of the run loop, the checks and locks before any
// run starts, config.json, and what the user is told when the runs stop.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "host/host.h"
#include "run/run_one.h"
#include "run/scheduler.h"

namespace nasdqn_app {

struct RunOptions {
  std::uint32_t checkpoint_every = 50;
  bool resume = false;
  // The plant is the program on the other end of a pipe (train --plant
  // stdio); without it an external plant is refused, as nothing would step it.
  bool plant_over_pipe = false;
};

// Parses --checkpoint-every and --resume. *handled false: not one of them.
bool parse_run_option(Args& args, RunOptions* r, bool* handled, std::string* error);

// Everything that can be checked before a run starts: every agent x seed
// of `o` as a RunSpec in *specs, each configuration validated, DIR/runs and
// DIR/checkpoints created, every run's lock taken (into *locks, held until
// the runs end) and then its files checked (resumable, or absent unless
// --force). A usage error (exit 2, one line) on the first problem.
int prepare_runs(const std::string& command, ExperimentOptions& o, const RunOptions& ro, std::vector<RunSpec>* specs,
                 std::vector<nasdqn_host::FileLock>* locks);

// Jobs of one sweep share DIR, and their parameters (apart from agent and
// seed) must be the same, or the report would mix experiments. Many jobs
// start at once: the first creates config.json (create_file_once: whole or
// absent, never two writers), every other one compares its own with it
// (a difference is an error unless --force).
bool share_config(const ExperimentOptions& o, std::string* error);

// The errors of the runs, one line each, and how to continue: kExitOk when
// every run finished, else kExitFailure. `resume_hint` is appended to the
// suggested --resume command line.
int report_schedule(const std::string& command, const ScheduleResult& r, const std::string& out_dir,
                    const std::string& resume_hint);

}  // namespace nasdqn_app
