#include "svg/svg_scatter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nasdqn_app {
namespace {

const char* const kInk = "#222222";
const char* const kMuted = "#666666";

bool plottable(double x, double y) { return x > 0.0 && std::isfinite(x) && std::isfinite(y); }

void draw_note(SvgDoc& doc, const ScatterChart& chart, const PlotFrame& frame) {
  if (chart.note.empty()) return;
  TextStyle t;
  t.anchor = TextAnchor::kMiddle;
  t.colour = kMuted;
  svg_text(doc, {frame.width / 2.0, 46.0}, chart.note, t);
}

// The narrowest plot a log axis of a few decades keeps readable: a legend
// of long entries widens the figure rather than squeezing the plot.
constexpr double kMinPlotWidth = 480.0;

}  // namespace

std::string render_scatter_chart(const ScatterChart& chart) {
  std::vector<LegendEntry> legend;
  for (const ScatterGroup& g : chart.groups) legend.push_back({g.label, g.colour, LegendMark::kDot});
  legend.push_back({chart.point_legend, "#aaaaaa", LegendMark::kDot});
  legend.push_back({chart.marker_legend, kInk, LegendMark::kDot});
  legend.push_back({chart.interval_legend, kMuted, LegendMark::kLine});
  for (const ReferenceLine& r : chart.references) legend.push_back({r.label, kMuted, LegendMark::kDashedLine});
  PlotFrame frame = chart.frame;
  if (!chart.note.empty()) frame.margin_top += 14.0;  // the note's line under the title
  const double legend_column = legend_width(legend);
  frame.width = std::max(frame.width, frame.margin_left + kMinPlotWidth + frame.margin_right + legend_column);
  SvgDoc doc;
  doc.width = frame.width;
  doc.height = frame.height;
  doc.title = frame.title;
  const PlotArea area = plot_area(frame, legend_column);

  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  const auto add = [&](double x, double y) {
    if (!plottable(x, y)) return;
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
  };
  for (const ScatterGroup& g : chart.groups) {
    for (std::size_t i = 0; i < g.x.size() && i < g.y.size(); ++i) add(g.x[i], g.y[i]);
    add(g.mean_x, g.mean_y);
    add(g.mean_x, g.ci_lo);
    add(g.mean_x, g.ci_hi);
  }
  if (x_lo > x_hi) {
    draw_frame(doc, frame, area);
    draw_note(doc, chart, frame);
    draw_no_data(doc, area, chart.empty_text);
    draw_legend(doc, area, legend);
    return svg_document(doc);
  }
  for (const ReferenceLine& r : chart.references) {
    y_lo = std::min(y_lo, r.y);
    y_hi = std::max(y_hi, r.y);
  }
  const LogTicks xt = log_ticks(x_lo, x_hi);
  const Ticks yt = nice_ticks(y_lo, y_hi, 6);
  const LinearScale ys{yt.lo, yt.hi, area.bottom, area.top};
  draw_y_axis(doc, area, ys, yt);
  draw_log_x_axis(doc, area, xt);
  for (const ReferenceLine& r : chart.references) {
    const double py = scale_px(ys, r.y);
    svg_line(doc, {area.left, py}, {area.right, py}, StrokeStyle{kMuted, 1.5, "6 4", 1.0});
    TextStyle t;
    t.anchor = TextAnchor::kEnd;
    t.colour = kMuted;
    svg_text(doc, {area.right - 6.0, py - 5.0}, r.label, t);
  }
  // Every run first, then the markers on top, so no run hides a mean.
  for (const ScatterGroup& g : chart.groups) {
    for (std::size_t i = 0; i < g.x.size() && i < g.y.size(); ++i) {
      if (!plottable(g.x[i], g.y[i])) continue;
      svg_circle(doc, {log_scale_px(area, xt, g.x[i]), scale_px(ys, g.y[i])}, 3.0, g.colour,
                 StrokeStyle{kInk, 0.0, "", 1.0}, 0.35);
    }
  }
  for (const ScatterGroup& g : chart.groups) {
    if (!plottable(g.mean_x, g.mean_y)) continue;
    const double px = log_scale_px(area, xt, g.mean_x);
    if (std::isfinite(g.ci_lo) && std::isfinite(g.ci_hi)) {
      const StrokeStyle ci{g.colour, 2.0, "", 1.0};
      svg_line(doc, {px, scale_px(ys, g.ci_lo)}, {px, scale_px(ys, g.ci_hi)}, ci);
      svg_line(doc, {px - 5.0, scale_px(ys, g.ci_lo)}, {px + 5.0, scale_px(ys, g.ci_lo)}, ci);
      svg_line(doc, {px - 5.0, scale_px(ys, g.ci_hi)}, {px + 5.0, scale_px(ys, g.ci_hi)}, ci);
    }
    svg_circle(doc, {px, scale_px(ys, g.mean_y)}, 6.0, g.colour, StrokeStyle{kInk, 1.5, "", 1.0});
  }
  draw_frame(doc, frame, area);
  draw_note(doc, chart, frame);
  draw_legend(doc, area, legend);
  return svg_document(doc);
}

}  // namespace nasdqn_app
