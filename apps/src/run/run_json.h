// DIR/runs/<stem>-run.json (format in common/run_files.h): written after
// every periodic checkpoint and at the end of every invocation of a run,
// finished, interrupted or diverged, and read back on resume for what
// resume needs (whether the run finished, the seconds spent so far). The
// report has its own, complete reader (report/run_parse_json.cpp).
#pragma once

#include <string>

#include "nasdqn/trainer.h"
#include "run/final_policies.h"
#include "run/run_one.h"

namespace nasdqn_app {

// `policies` (finished runs only, else null) adds greedy_mean and
// greedy_std, and final_switch with greedy_mean_post_update.
std::string run_json(const RunSpec& spec, const nasdqn::Trainer& t, const RunResult& r,
                     const FinalPolicies* policies);

// What a run's JSON says: whether the run finished, and the seconds spent
// so far. A missing or unparsable file says "not finished" (a run killed
// before its first run.json; resume then starts from the checkpoint); a
// file that exists but cannot be read is an error, not a guess.
struct RunJsonState {
  bool finished = false;
  double train_seconds = 0;
  double switch_seconds = 0;
};
bool read_run_json_state(const std::string& path, RunJsonState* state, std::string* error);

}  // namespace nasdqn_app
