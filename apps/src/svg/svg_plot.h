// The four chart kinds of the report, each a plain description struct and
// one render function returning a complete SVG document:
//   line chart  - series with an optional shaded band (e.g. min-max over
//                 seeds) and dashed horizontal reference lines;
//   box chart   - one box per group (quartiles, median, min-max whiskers)
//                 with every value drawn as a point on top;
//   bar chart   - grouped bars with optional error bars and a note above
//                 each category (e.g. "2/3 reached");
//   timeline    - a categorical strip: one row per category, filled spans
//                 where it was active, vertical markers for events.
// NaN marks a missing value everywhere: a gap in a line, no bar, no point.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "svg/svg_axes.h"

namespace nasdqn_app {

struct LineSeries {
  std::string label;
  std::string colour;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> band_lo;   // empty, or one per x
  std::vector<double> band_hi;
};

struct ReferenceLine {
  double y = 0.0;
  std::string label;   // written at the right end, above the line
};

struct LineChart {
  PlotFrame frame;
  std::vector<LineSeries> series;
  std::vector<ReferenceLine> references;
  std::string band_legend;   // legend text for the bands ("" for none)
};
std::string render_line_chart(const LineChart& chart);

struct BoxGroup {
  std::string label;
  std::string colour;
  std::vector<double> values;   // NaN values are left out
};

struct BoxChart {
  PlotFrame frame;
  std::vector<BoxGroup> groups;
};
std::string render_box_chart(const BoxChart& chart);

struct BarSeries {
  std::string label;
  std::string colour;
  std::vector<double> values;                // one per category; NaN = no bar
  std::vector<double> errors;                // empty or one per category; NaN = none
  std::vector<std::string> category_colours; // empty, or overrides `colour` per category
};

struct BarChart {
  PlotFrame frame;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  std::vector<std::string> notes;   // empty or one per category ('\n' for two lines)
  bool legend = true;
  bool rotate_labels = false;       // for many or long category names
};
std::string render_bar_chart(const BarChart& chart);

struct TimelineSpan {
  std::size_t row = 0;
  double x0 = 0.0;
  double x1 = 0.0;
  std::string colour;
};

struct TimelineChart {
  PlotFrame frame;
  std::vector<std::string> rows;     // top to bottom
  std::vector<TimelineSpan> spans;
  std::vector<double> markers;       // x of vertical dashed lines
  double x_lo = 0.0;
  double x_hi = 1.0;
  std::vector<LegendEntry> legend;
};
std::string render_timeline_chart(const TimelineChart& chart);

}  // namespace nasdqn_app
