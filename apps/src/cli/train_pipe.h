// `nasdqn train --plant stdio`: one run whose plant is the program on the
// other end of standard input and output (run/plant_pipe.h).
#pragma once

#include "cli/cli_common.h"
#include "cli/run_setup.h"

namespace nasdqn_app {

// Reads the plant's header, then trains the run `o` names over the pipe.
// Exit 0 when it finished or standard input ended (a clean stop: --resume
// continues), 1 when interrupted or failed, 2 for bad input (one line on
// standard error; the last checkpoint is intact).
int train_over_pipe(ExperimentOptions& o, const RunOptions& ro, bool with_q);

}  // namespace nasdqn_app
