// summary.json: the per-agent summaries, P(beat), the claim verdicts and the
// per-run metrics for other programs. Valid JSON always: a missing number is
// null, never NaN.
#pragma once

#include <string>

#include "report/report_contents.h"

namespace nasdqn_app {

std::string summary_json(const ReportContents& report);

}  // namespace nasdqn_app
