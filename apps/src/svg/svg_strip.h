// A fifth chart kind beside svg_plot.h: a strip (dot) plot, one column per
// group with every value drawn as a point, spread sideways so equal values
// stay visible, and the group's mean as a bar with its confidence interval
// as a vertical line with caps. For distributions with many values per
// group (every architecture switch of every seed), where a box would hide
// how few or how many there are.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "svg/svg_axes.h"

namespace nasdqn_app {

struct StripGroup {
  std::string label;
  std::string colour;
  std::vector<double> values;   // NaN values are left out
  double mean = 0.0;            // NaN: no mean bar
  double ci_lo = 0.0;           // NaN: no interval
  double ci_hi = 0.0;
};

struct StripChart {
  PlotFrame frame;
  std::vector<StripGroup> groups;
  std::string point_legend = "one point per value";
  std::string mean_legend = "mean";
  std::string interval_legend = "95% CI of the mean";
  bool zero_line = false;       // a dashed line at y = 0 (always in range)
  std::string empty_text = "no data";   // shown when there are no groups
};
std::string render_strip_chart(const StripChart& chart);

// The sideways offset of the i-th point of a column, in (-0.5, 0.5) of the
// column's width: the fractional parts of i times the golden ratio, which
// spread any number of points evenly without a random generator (the same
// data always gives the same figure).
double strip_offset(std::size_t i);

}  // namespace nasdqn_app
