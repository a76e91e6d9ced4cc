// What each agent's deployed policy costs per action against what it earns:
// the plane of multiply-accumulates per forward pass (deployed_network.h;
// log scale, since the shapes span decades) against the greedy mean of the
// deployed policy, as % of the DP optimum where the yardstick is known and
// as the return otherwise. One point per run, one marker per agent at its
// means with the 95% bootstrap CI of the greedy mean; the fixed networks
// are on it too, as the reference a searching agent has to beat at equal
// cost. Agents with no run whose deployed network is known (runs written
// before run.json named it, for the searching agents) are left out and
// listed, rather than placed at a guessed cost.
//
// Pure: from the assembled report contents, for the run report
// (cost_plane.svg) and the study report (cost_plane_<scenario>.svg).
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"
#include "report/yardstick.h"

namespace nasdqn_app {

struct CostPlaneAgent {
  std::string agent;
  std::string label;
  std::string colour;
  // Per run with a known deployed network and a greedy mean, seed order.
  std::vector<double> macs;
  std::vector<double> score;   // greedy mean, % of optimal when percent
  double mean_macs = 0.0;
  MetricSummary score_summary; // over the same runs: mean and 95% CI
};

struct CostPlane {
  bool percent = false;                  // y in % of the optimum
  std::vector<CostPlaneAgent> agents;    // report order; those with a run on the plane
  // Per agent whose runs kept their candidates (race, grow): the Pareto
  // set of the final candidates (race_tables.h), a point per shape at its
  // MACs and mean greedy return; no marker.
  std::vector<CostPlaneAgent> pareto;
  std::vector<std::string> left_out;     // labels of the others
};

// The yardstick's optimum turns the greedy means into % of it; an unknown
// yardstick (the run report on the paper's pendulum, which solves no DP)
// keeps the return.
CostPlane cost_plane_of(const ReportContents& report, const Yardstick& yardstick);

std::string cost_plane_svg(const CostPlane& plane, const std::string& title);

// One paragraph under the figure: what a point and a marker are, and which
// agents are left out.
std::string cost_plane_caption(const CostPlane& plane);

// The table beside it: per agent, how many runs have a known deployed
// network, their mean multiply-accumulates per action and each shape seen
// with its number of runs.
std::vector<std::string> cost_table_header();
std::vector<std::vector<std::string>> cost_table_rows(const ReportContents& report);

// What the table's numbers are, for the line above it.
extern const char* const kCostTableNote;

}  // namespace nasdqn_app
