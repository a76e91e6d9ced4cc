// The report's figures, one SVG document each, built from the assembled
// report with the chart kinds of svg_plot.h. Every figure uses the agents'
// fixed colours and labels (report_agents.h).
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

struct Figure {
  std::string file_name;   // under DIR/figures/, e.g. "learning_curves.svg"
  std::string caption;     // one sentence for the HTML page
  std::string svg;         // the complete document
};

// In page order: learning_curves, final_performance, episodes_to_threshold,
// stability, compute_cost, architecture_frequency, switch_dip, cost_plane
// (cost_plane.h), then
// architecture_over_time_<agent>-seed<K> for every run of an agent that
// changes architecture (agent_changes_architecture).
std::vector<Figure> build_figures(const ReportContents& report);

// The paper's 27 configurations in index order (L-major, then U, then
// activation relu/tanh/lrelu): "2x32-relu", "2x32-tanh", ... "4x128-lrelu".
std::vector<std::string> paper_arch_names();

}  // namespace nasdqn_app
