// A sixth chart kind beside svg_plot.h and svg_strip.h: a scatter plot on a
// logarithmic x axis, for a cost that spans decades (multiply-accumulates
// per action: 1,216 for 2x32 to 49,920 for 4x128) against a return. Each
// group draws every point small and light, and one marker at its mean with
// the interval of its y as a vertical bar with caps, so the groups read as
// places on the plane and the runs show how far they spread.
#pragma once

#include <string>
#include <vector>

#include "svg/svg_axes.h"
#include "svg/svg_plot.h"

namespace nasdqn_app {

struct ScatterGroup {
  std::string label;
  std::string colour;
  std::vector<double> x;        // > 0; a point with x <= 0 or NaN is left out
  std::vector<double> y;        // one per x; NaN is left out
  double mean_x = 0.0;          // the marker; NaN: none
  double mean_y = 0.0;
  double ci_lo = 0.0;           // NaN: no interval
  double ci_hi = 0.0;
};

struct ScatterChart {
  PlotFrame frame;
  std::vector<ScatterGroup> groups;
  std::vector<ReferenceLine> references;   // dashed horizontal lines (e.g. the optimum)
  std::string point_legend = "one point per run";
  std::string marker_legend = "mean";
  std::string interval_legend = "95% CI of the mean";
  std::string empty_text = "no data";
  std::string note;   // one line under the title (what the plot leaves out), "" for none
};
std::string render_scatter_chart(const ScatterChart& chart);

}  // namespace nasdqn_app
