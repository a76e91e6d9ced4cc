// The per-switch lines `nasdqn train` prints when its run has finished: what
// each transfer kept (Q drift before and after distillation, greedy
// agreement on the probes) and what the switch cost in return (the dip of
// the 20 episodes after it against the 20 before, and the recovery), read
// back from the run's own files so they say what the files say. A race's
// switches are promotions, which transfer nothing.
#pragma once

#include <string>

#include "report/run_reader.h"

namespace nasdqn_app {

// One line per switched (or refused) decision row, or one line saying the
// run never switched; "" when the run has no decisions file.
std::string switch_summary_text(const RunData& run);

}  // namespace nasdqn_app
