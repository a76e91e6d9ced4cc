#include "svg/svg_strip.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nasdqn_app {
namespace {

const char* const kInk = "#222222";
const char* const kMuted = "#666666";

}  // namespace

double strip_offset(std::size_t i) {
  const double golden = 0.6180339887498949;
  const double f = static_cast<double>(i) * golden;
  return (f - std::floor(f)) - 0.5;
}

std::string render_strip_chart(const StripChart& chart) {
  SvgDoc doc;
  doc.width = chart.frame.width;
  doc.height = chart.frame.height;
  doc.title = chart.frame.title;
  std::vector<LegendEntry> legend = {{chart.point_legend, kMuted, LegendMark::kDot},
                                     {chart.mean_legend, kInk, LegendMark::kLine},
                                     {chart.interval_legend, kMuted, LegendMark::kLine}};
  if (chart.zero_line) legend.push_back({"0 (no change)", kMuted, LegendMark::kDashedLine});
  const PlotArea area = plot_area(chart.frame, legend_width(legend));

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto add = [&](double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (const StripGroup& g : chart.groups) {
    for (const double v : g.values) add(v);
    add(g.mean);
    add(g.ci_lo);
    add(g.ci_hi);
  }
  if (chart.groups.empty() || lo > hi) {
    draw_frame(doc, chart.frame, area);
    draw_no_data(doc, area, chart.empty_text);
    draw_legend(doc, area, legend);
    return svg_document(doc);
  }
  if (chart.zero_line) add(0.0);
  const Ticks yt = nice_ticks(lo, hi, 6);
  const LinearScale ys{yt.lo, yt.hi, area.bottom, area.top};
  draw_y_axis(doc, area, ys, yt);
  if (chart.zero_line) {
    const double py = scale_px(ys, 0.0);
    svg_line(doc, {area.left, py}, {area.right, py}, StrokeStyle{kMuted, 1.5, "6 4", 1.0});
  }

  const double slot = (area.right - area.left) / static_cast<double>(chart.groups.size());
  const double column = std::min(90.0, slot * 0.6);
  std::vector<std::string> labels;
  std::vector<double> centres;
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const StripGroup& group = chart.groups[g];
    const double cx = area.left + slot * (static_cast<double>(g) + 0.5);
    labels.push_back(group.label);
    centres.push_back(cx);
    std::size_t i = 0;
    for (const double v : group.values) {
      if (!std::isfinite(v)) continue;
      svg_circle(doc, {cx + strip_offset(i) * column, scale_px(ys, v)}, 3.5, group.colour,
                 StrokeStyle{kInk, 0.8, "", 1.0});
      ++i;
    }
    // Beside the column rather than over it, so a dense column cannot hide
    // the interval; the mean bar reaches across both.
    if (std::isfinite(group.ci_lo) && std::isfinite(group.ci_hi)) {
      const StrokeStyle ci{kMuted, 2.0, "", 1.0};
      const double x = cx + column / 2.0 + 8.0;
      svg_line(doc, {x, scale_px(ys, group.ci_lo)}, {x, scale_px(ys, group.ci_hi)}, ci);
      svg_line(doc, {x - 5.0, scale_px(ys, group.ci_lo)}, {x + 5.0, scale_px(ys, group.ci_lo)}, ci);
      svg_line(doc, {x - 5.0, scale_px(ys, group.ci_hi)}, {x + 5.0, scale_px(ys, group.ci_hi)}, ci);
    }
    if (std::isfinite(group.mean)) {
      const double py = scale_px(ys, group.mean);
      svg_line(doc, {cx - column / 2.0, py}, {cx + column / 2.0 + 13.0, py}, StrokeStyle{kInk, 3.0, "", 1.0});
    }
  }
  draw_x_categories(doc, area, labels, centres, false);
  draw_frame(doc, chart.frame, area);
  draw_legend(doc, area, legend);
  return svg_document(doc);
}

}  // namespace nasdqn_app
