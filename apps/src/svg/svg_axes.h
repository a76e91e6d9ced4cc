// The furniture every chart shares: frame and margins, linear scales with
// "nice" ticks (steps of 1, 2 or 5 times a power of ten), axes, title,
// axis labels and a legend in a column right of the plot.
#pragma once

#include <string>
#include <vector>

#include "svg/svg_canvas.h"

namespace nasdqn_app {

struct PlotFrame {
  double width = 800.0;
  double height = 450.0;
  std::string title;
  std::string x_label;   // with units, e.g. "episode"
  std::string y_label;   // with units, e.g. "return (sum of rewards)"
  double margin_left = 84.0;
  double margin_right = 24.0;   // plus the legend column, when there is one
  double margin_top = 52.0;
  double margin_bottom = 62.0;
};

// The plot's pixel box (y grows downward, as in SVG).
struct PlotArea {
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
};

enum class LegendMark { kSwatch, kLine, kDashedLine, kDot };

struct LegendEntry {
  std::string label;
  std::string colour;
  LegendMark mark = LegendMark::kSwatch;
};

// Width the legend column needs (0 for no entries).
double legend_width(const std::vector<LegendEntry>& entries);

PlotArea plot_area(const PlotFrame& frame, double legend_column);

struct LinearScale {
  double lo = 0.0, hi = 1.0;        // data range
  double px_lo = 0.0, px_hi = 1.0;  // pixels lo and hi map to
};
double scale_px(const LinearScale& s, double v);

struct Ticks {
  double lo = 0.0, hi = 1.0;   // the data range widened to whole steps
  double step = 1.0;
  std::vector<double> values;
};

// About `target` ticks covering [lo, hi]; an empty or non-finite range is
// widened so there is always something to draw.
Ticks nice_ticks(double lo, double hi, int target);

// Ticks for a logarithmic axis over [lo, hi] (both > 0): the range widened
// to whole decades, ticks at 1, 2 and 5 times each power of ten inside it.
// A range that is not positive and finite gives 1..10.
struct LogTicks {
  double lo = 1.0, hi = 10.0;   // powers of ten
  std::vector<double> values;
};
LogTicks log_ticks(double lo, double hi);

// A tick value with as many decimals as the step needs ("0.25", "1500").
std::string tick_label(double v, double step);

// Title, axis labels and the plot's outline.
void draw_frame(SvgDoc& doc, const PlotFrame& frame, const PlotArea& area);

// Ticks, labels and light grid lines across the plot.
void draw_y_axis(SvgDoc& doc, const PlotArea& area, const LinearScale& y, const Ticks& ticks);
void draw_x_axis(SvgDoc& doc, const PlotArea& area, const LinearScale& x, const Ticks& ticks);

// Category labels centred at the given x positions; rotated (-55 degrees)
// when there are too many to sit side by side.
void draw_x_categories(SvgDoc& doc, const PlotArea& area, const std::vector<std::string>& labels,
                       const std::vector<double>& centres, bool rotate);

void draw_legend(SvgDoc& doc, const PlotArea& area, const std::vector<LegendEntry>& entries);

// Ticks, labels ("1000", "2000", "5000", ...) and light grid lines of a
// logarithmic x axis; decades get a darker grid line.
void draw_log_x_axis(SvgDoc& doc, const PlotArea& area, const LogTicks& ticks);
double log_scale_px(const PlotArea& area, const LogTicks& ticks, double v);

// "no data" in the middle of an empty plot.
void draw_no_data(SvgDoc& doc, const PlotArea& area, const std::string& why);

}  // namespace nasdqn_app
