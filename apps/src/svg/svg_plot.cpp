#include "svg/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/stats.h"

namespace nasdqn_app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kInk = "#222222";
const char* const kMuted = "#666666";

struct Range {
  double lo = kInf;
  double hi = -kInf;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

LinearScale x_scale(const Ticks& t, const PlotArea& a) { return LinearScale{t.lo, t.hi, a.left, a.right}; }
LinearScale y_scale(const Ticks& t, const PlotArea& a) { return LinearScale{t.lo, t.hi, a.bottom, a.top}; }

// Runs of indices where every given vector is finite: a NaN splits a line
// (or a band) instead of being drawn as a spike to zero.
std::vector<std::pair<std::size_t, std::size_t>> finite_runs(const std::vector<const std::vector<double>*>& vs,
                                                             std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t i = 0;
  while (i < n) {
    auto ok = [&](std::size_t k) {
      for (const auto* v : vs) {
        if (!std::isfinite((*v)[k])) return false;
      }
      return true;
    };
    while (i < n && !ok(i)) ++i;
    const std::size_t start = i;
    while (i < n && ok(i)) ++i;
    if (i > start) runs.emplace_back(start, i);
  }
  return runs;
}

TextStyle note_style() {
  TextStyle s;
  s.size = 12.0;
  s.anchor = TextAnchor::kMiddle;
  s.colour = kInk;
  return s;
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

}  // namespace

std::string render_line_chart(const LineChart& chart) {
  SvgDoc doc;
  doc.width = chart.frame.width;
  doc.height = chart.frame.height;
  doc.title = chart.frame.title;

  std::vector<LegendEntry> legend;
  for (const LineSeries& s : chart.series) legend.push_back({s.label, s.colour, LegendMark::kLine});
  if (!chart.band_legend.empty()) legend.push_back({chart.band_legend, "#bbbbbb", LegendMark::kSwatch});
  for (const ReferenceLine& r : chart.references) legend.push_back({r.label, kMuted, LegendMark::kDashedLine});
  const PlotArea area = plot_area(chart.frame, legend_width(legend));

  Range xr, yr;
  for (const LineSeries& s : chart.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
      if (i < s.band_lo.size()) yr.add(s.band_lo[i]);
      if (i < s.band_hi.size()) yr.add(s.band_hi[i]);
    }
  }
  if (xr.empty()) {
    draw_frame(doc, chart.frame, area);
    draw_no_data(doc, area, "no data");
    draw_legend(doc, area, legend);
    return svg_document(doc);
  }
  for (const ReferenceLine& r : chart.references) yr.add(r.y);
  const Ticks xt = nice_ticks(xr.lo, xr.hi, 8);
  const Ticks yt = nice_ticks(yr.lo, yr.hi, 6);
  const LinearScale xs = x_scale(xt, area);
  const LinearScale ys = y_scale(yt, area);
  draw_y_axis(doc, area, ys, yt);
  draw_x_axis(doc, area, xs, xt);

  for (const LineSeries& s : chart.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.band_lo.size() < n || s.band_hi.size() < n) continue;
    for (const auto& run : finite_runs({&s.x, &s.band_lo, &s.band_hi}, n)) {
      std::vector<SvgPoint> poly;
      for (std::size_t i = run.first; i < run.second; ++i) poly.push_back({scale_px(xs, s.x[i]), scale_px(ys, s.band_hi[i])});
      for (std::size_t i = run.second; i-- > run.first;) poly.push_back({scale_px(xs, s.x[i]), scale_px(ys, s.band_lo[i])});
      svg_polygon(doc, poly, s.colour, 0.18);
    }
  }
  for (const LineSeries& s : chart.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    StrokeStyle stroke;
    stroke.colour = s.colour;
    stroke.width = 2.0;
    for (const auto& run : finite_runs({&s.x, &s.y}, n)) {
      std::vector<SvgPoint> line;
      for (std::size_t i = run.first; i < run.second; ++i) line.push_back({scale_px(xs, s.x[i]), scale_px(ys, s.y[i])});
      if (line.size() == 1) {
        svg_circle(doc, line[0], 2.5, s.colour, StrokeStyle{kInk, 0.0, "", 1.0});
      } else {
        svg_polyline(doc, line, stroke);
      }
    }
  }
  for (const ReferenceLine& r : chart.references) {
    const double py = scale_px(ys, r.y);
    svg_line(doc, {area.left, py}, {area.right, py}, StrokeStyle{kMuted, 1.5, "6 4", 1.0});
    TextStyle t = note_style();
    t.anchor = TextAnchor::kEnd;
    t.colour = kMuted;
    svg_text(doc, {area.right - 6.0, py - 5.0}, r.label, t);
  }
  draw_frame(doc, chart.frame, area);
  draw_legend(doc, area, legend);
  return svg_document(doc);
}

std::string render_box_chart(const BoxChart& chart) {
  SvgDoc doc;
  doc.width = chart.frame.width;
  doc.height = chart.frame.height;
  doc.title = chart.frame.title;
  const std::vector<LegendEntry> legend = {
      {"median", kInk, LegendMark::kLine},
      {"box: quartiles", "#bbbbbb", LegendMark::kSwatch},
      {"whiskers: min to max", kMuted, LegendMark::kLine},
      {"one point per run", kInk, LegendMark::kDot},
  };
  const PlotArea area = plot_area(chart.frame, legend_width(legend));

  Range yr;
  std::vector<std::vector<double>> values(chart.groups.size());
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    for (const double v : chart.groups[g].values) {
      if (std::isfinite(v)) values[g].push_back(v);
      yr.add(v);
    }
  }
  const Ticks yt = yr.empty() ? nice_ticks(0.0, 1.0, 6) : nice_ticks(yr.lo, yr.hi, 6);
  const LinearScale ys = y_scale(yt, area);
  draw_y_axis(doc, area, ys, yt);

  const double slot = (area.right - area.left) / static_cast<double>(std::max<std::size_t>(chart.groups.size(), 1));
  const double box_w = std::min(70.0, slot * 0.5);
  std::vector<std::string> labels;
  std::vector<double> centres;
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const BoxGroup& group = chart.groups[g];
    const double cx = area.left + slot * (static_cast<double>(g) + 0.5);
    labels.push_back(group.label);
    centres.push_back(cx);
    if (values[g].empty()) {
      TextStyle t = note_style();
      t.colour = kMuted;
      svg_text(doc, {cx, (area.top + area.bottom) / 2.0}, "no data", t);
      continue;
    }
    const BoxStats b = box_stats(values[g]);
    const StrokeStyle whisker{group.colour, 1.5, "", 1.0};
    svg_line(doc, {cx, scale_px(ys, b.min)}, {cx, scale_px(ys, b.q1)}, whisker);
    svg_line(doc, {cx, scale_px(ys, b.q3)}, {cx, scale_px(ys, b.max)}, whisker);
    svg_line(doc, {cx - box_w / 4.0, scale_px(ys, b.min)}, {cx + box_w / 4.0, scale_px(ys, b.min)}, whisker);
    svg_line(doc, {cx - box_w / 4.0, scale_px(ys, b.max)}, {cx + box_w / 4.0, scale_px(ys, b.max)}, whisker);
    const double top = scale_px(ys, b.q3);
    const double bottom = scale_px(ys, b.q1);
    svg_rect(doc, cx - box_w / 2.0, top, box_w, std::max(bottom - top, 1.0), group.colour, 0.3,
             StrokeStyle{group.colour, 2.0, "", 1.0});
    svg_line(doc, {cx - box_w / 2.0, scale_px(ys, b.median)}, {cx + box_w / 2.0, scale_px(ys, b.median)},
             StrokeStyle{kInk, 3.0, "", 1.0});
    // Points spread sideways in input order so equal values stay visible.
    const std::size_t n = values[g].size();
    const double spread = n > 1 ? std::min(12.0, box_w * 0.7 / static_cast<double>(n - 1)) : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = (static_cast<double>(i) - static_cast<double>(n - 1) / 2.0) * spread;
      svg_circle(doc, {cx + dx, scale_px(ys, values[g][i])}, 4.5, group.colour, StrokeStyle{kInk, 1.2, "", 1.0});
    }
  }
  draw_x_categories(doc, area, labels, centres, false);
  draw_frame(doc, chart.frame, area);
  draw_legend(doc, area, legend);
  return svg_document(doc);
}

std::string render_bar_chart(const BarChart& chart) {
  SvgDoc doc;
  doc.width = chart.frame.width;
  doc.height = chart.frame.height;
  doc.title = chart.frame.title;
  std::vector<LegendEntry> legend;
  if (chart.legend) {
    for (const BarSeries& s : chart.series) legend.push_back({s.label, s.colour, LegendMark::kSwatch});
  }
  const PlotArea area = plot_area(chart.frame, legend_width(legend));
  const std::size_t nc = chart.categories.size();
  const std::size_t ns = chart.series.size();

  auto value = [&](std::size_t s, std::size_t c) {
    const BarSeries& b = chart.series[s];
    return c < b.values.size() ? b.values[c] : kNaN;
  };
  auto error = [&](std::size_t s, std::size_t c) {
    const BarSeries& b = chart.series[s];
    return c < b.errors.size() ? b.errors[c] : kNaN;
  };
  auto upper = [&](std::size_t s, std::size_t c) {
    const double v = value(s, c), e = error(s, c);
    return std::isfinite(e) ? std::max(v + e, v) : v;
  };
  auto lower = [&](std::size_t s, std::size_t c) {
    const double v = value(s, c), e = error(s, c);
    return std::isfinite(e) ? std::min(v - e, v) : v;
  };

  Range yr;
  yr.add(0.0);
  bool any_bar = false;
  for (std::size_t s = 0; s < ns; ++s) {
    for (std::size_t c = 0; c < nc; ++c) {
      if (!std::isfinite(value(s, c))) continue;
      any_bar = true;
      yr.add(upper(s, c));
      yr.add(lower(s, c));
    }
  }
  if (yr.hi <= yr.lo) yr.hi = yr.lo + 1.0;
  // Room above the tallest bar for the tallest note: its lines in pixels,
  // turned into data units of the plot height that remains.
  std::size_t note_lines = 0;
  for (const std::string& n : chart.notes) note_lines = std::max(note_lines, n.empty() ? 0 : line_count(n));
  if (note_lines > 0) {
    const double px = static_cast<double>(note_lines) * 14.4 + 12.0;
    const double h = area.bottom - area.top;
    yr.hi += (yr.hi - yr.lo) * px / std::max(h - px, 1.0);
  }
  const Ticks yt = nice_ticks(yr.lo, yr.hi, 6);
  const LinearScale ys = y_scale(yt, area);
  draw_y_axis(doc, area, ys, yt);
  const double base = scale_px(ys, 0.0);

  const double slot = (area.right - area.left) / static_cast<double>(std::max<std::size_t>(nc, 1));
  const double group_w = slot * 0.76;
  const double bar_w = group_w / static_cast<double>(std::max<std::size_t>(ns, 1));
  std::vector<double> centres;
  for (std::size_t c = 0; c < nc; ++c) {
    const double gx = area.left + slot * static_cast<double>(c) + (slot - group_w) / 2.0;
    centres.push_back(gx + group_w / 2.0);
    double top_of_group = kInf;
    for (std::size_t s = 0; s < ns; ++s) {
      const double v = value(s, c);
      if (!std::isfinite(v)) continue;
      const BarSeries& b = chart.series[s];
      const std::string& colour = c < b.category_colours.size() ? b.category_colours[c] : b.colour;
      const double x = gx + bar_w * static_cast<double>(s);
      const double py = scale_px(ys, v);
      svg_rect(doc, x + 1.0, std::min(py, base), bar_w - 2.0, std::max(std::fabs(base - py), 0.5), colour, 1.0,
               StrokeStyle{kInk, 0.0, "", 1.0});
      const double e = error(s, c);
      if (std::isfinite(e) && e > 0.0) {
        const double cx = x + bar_w / 2.0;
        const double cap = std::min(bar_w * 0.2, 8.0);
        const StrokeStyle err{kInk, 1.5, "", 1.0};
        const double y_hi = scale_px(ys, v + e);
        const double y_lo = scale_px(ys, v - e);
        svg_line(doc, {cx, y_lo}, {cx, y_hi}, err);
        svg_line(doc, {cx - cap, y_hi}, {cx + cap, y_hi}, err);
        svg_line(doc, {cx - cap, y_lo}, {cx + cap, y_lo}, err);
      }
      top_of_group = std::min(top_of_group, scale_px(ys, upper(s, c)));
    }
    if (c < chart.notes.size() && !chart.notes[c].empty()) {
      const double anchor_y = std::isfinite(top_of_group) ? std::min(top_of_group, base) : base;
      const double lines = static_cast<double>(line_count(chart.notes[c]));
      svg_text(doc, {centres.back(), anchor_y - 8.0 - (lines - 1.0) * 14.4}, chart.notes[c], note_style());
    }
  }
  if (yt.lo < 0.0) svg_line(doc, {area.left, base}, {area.right, base}, StrokeStyle{kInk, 1.0, "", 1.0});
  if (!any_bar && chart.notes.empty()) draw_no_data(doc, area, "no data");
  draw_x_categories(doc, area, chart.categories, centres, chart.rotate_labels);
  draw_frame(doc, chart.frame, area);
  draw_legend(doc, area, legend);
  return svg_document(doc);
}

std::string render_timeline_chart(const TimelineChart& chart) {
  SvgDoc doc;
  doc.width = chart.frame.width;
  doc.height = chart.frame.height;
  doc.title = chart.frame.title;
  const PlotArea area = plot_area(chart.frame, legend_width(chart.legend));
  const double x_hi = chart.x_hi > chart.x_lo ? chart.x_hi : chart.x_lo + 1.0;
  const LinearScale xs{chart.x_lo, x_hi, area.left, area.right};
  const Ticks xt = nice_ticks(chart.x_lo, x_hi, 8);
  draw_x_axis(doc, area, xs, xt);

  const std::size_t nr = std::max<std::size_t>(chart.rows.size(), 1);
  const double row_h = (area.bottom - area.top) / static_cast<double>(nr);
  TextStyle label;
  label.size = 12.0;
  label.anchor = TextAnchor::kEnd;
  for (std::size_t r = 0; r < chart.rows.size(); ++r) {
    const double y = area.top + row_h * static_cast<double>(r);
    if (r > 0) svg_line(doc, {area.left, y}, {area.right, y}, StrokeStyle{"#eeeeee", 1.0, "", 1.0});
    svg_text(doc, {area.left - 8.0, y + row_h / 2.0 + 4.0}, chart.rows[r], label);
  }
  for (const TimelineSpan& s : chart.spans) {
    if (s.row >= chart.rows.size()) continue;
    const double x0 = scale_px(xs, std::max(s.x0, chart.x_lo));
    const double x1 = scale_px(xs, std::min(s.x1, x_hi));
    const double y = area.top + row_h * (static_cast<double>(s.row) + 0.12);
    svg_rect(doc, x0, y, std::max(x1 - x0, 1.0), row_h * 0.76, s.colour, 1.0, StrokeStyle{kInk, 0.0, "", 1.0});
  }
  for (const double m : chart.markers) {
    if (m < chart.x_lo || m > x_hi) continue;
    const double px = scale_px(xs, m);
    svg_line(doc, {px, area.top}, {px, area.bottom}, StrokeStyle{kMuted, 1.0, "4 3", 1.0});
  }
  if (chart.spans.empty()) draw_no_data(doc, area, "no architecture data");
  draw_frame(doc, chart.frame, area);
  draw_legend(doc, area, chart.legend);
  return svg_document(doc);
}

}  // namespace nasdqn_app
