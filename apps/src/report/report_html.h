// report.html: one self-contained page (inline CSS, figures inlined as SVG
// markup, no scripts, no external resources) so it can be mailed or
// archived as a single file and still show everything.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"
#include "report/report_figures.h"

namespace nasdqn_app {

std::string report_html(const ReportContents& report, const std::vector<Figure>& figures);

}  // namespace nasdqn_app
