// report.html: one self-contained page (inline CSS, figures inlined as SVG
// markup, no scripts, no external resources) so it can be mailed or
// archived as a single file and still show everything.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"
#include "report/report_figures.h"

namespace nasdqn_app {

// An HTML table, cells escaped; `css_class` (may be null) on the element.
std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                       const char* css_class = nullptr);

std::string report_html(const ReportContents& report, const std::vector<Figure>& figures);

}  // namespace nasdqn_app
