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

// What shows the runs' progress while run_all executes them: run/ keeps
// the figures (RunProgress, updated by the workers), the caller chooses
// how to show them (cli/progress.h draws them on stderr). start comes
// once every run has its RunProgress, stop after the last worker ended;
// `runs` and `costs` (relative cost per run), both in the order of
// `specs`, stay valid until stop returns.
class ProgressDisplay {
 public:
  virtual ~ProgressDisplay() = default;
  virtual void start(const std::vector<RunProgress*>& runs, const std::vector<double>& costs) = 0;
  virtual void stop() = 0;
};

ScheduleResult run_all(const std::vector<RunSpec>& specs, unsigned jobs, ProgressDisplay* display);

}  // namespace nasdqn_app
