// Runs a list of independent training runs on N worker threads, the most
// expensive first (so the longest run does not start last and finish alone).
#pragma once

#include <string>
#include <vector>

#include "run/run_one.h"

namespace nasdqn_app {

struct ScheduleResult {
  bool all_ok = true;
  bool interrupted = false;
  std::vector<std::string> errors;
  // One line per run stopped by divergence (RunResult::divergence_line);
  // the other runs go on.
  std::vector<std::string> diverged;
};

ScheduleResult run_all(const std::vector<RunSpec>& specs, unsigned jobs);

}  // namespace nasdqn_app
