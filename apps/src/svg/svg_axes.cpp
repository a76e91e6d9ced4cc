#include "svg/svg_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nasdqn_app {
namespace {

constexpr double kTickFont = 12.0;
constexpr double kLabelFont = 14.0;
constexpr double kTitleFont = 18.0;
constexpr double kLegendFont = 13.0;
constexpr double kLegendRow = 22.0;
const char* const kAxisColour = "#333333";
const char* const kGridColour = "#e3e3e3";

}  // namespace

double legend_width(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return 0.0;
  double widest = 0.0;
  for (const LegendEntry& e : entries) widest = std::max(widest, svg_text_width(e.label, kLegendFont));
  return 16.0 + 26.0 + widest + 8.0;
}

PlotArea plot_area(const PlotFrame& frame, double legend_column) {
  PlotArea a;
  a.left = frame.margin_left;
  a.top = frame.margin_top;
  a.right = frame.width - frame.margin_right - legend_column;
  a.bottom = frame.height - frame.margin_bottom;
  if (a.right < a.left + 40.0) a.right = a.left + 40.0;
  if (a.bottom < a.top + 40.0) a.bottom = a.top + 40.0;
  return a;
}

double scale_px(const LinearScale& s, double v) {
  if (s.hi == s.lo) return (s.px_lo + s.px_hi) / 2.0;
  return s.px_lo + (v - s.lo) / (s.hi - s.lo) * (s.px_hi - s.px_lo);
}

Ticks nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi < lo) std::swap(lo, hi);
  // Values that differ only by rounding (a rolling mean of a constant) are
  // one value: a range of a few ulps would ask for 10^16 ticks.
  if (hi - lo <= 1e-9 * std::max(std::fabs(lo), std::fabs(hi))) {
    lo = hi = (lo + hi) / 2.0;
  }
  if (hi == lo) {
    const double pad = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / static_cast<double>(std::max(target, 1));
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double unit = norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0;
  Ticks t;
  t.step = unit * mag;
  // A tiny tolerance keeps 150.0000000001 from adding a whole empty step.
  const double first = std::floor(lo / t.step + 1e-9);
  const double last = std::ceil(hi / t.step - 1e-9);
  t.lo = first * t.step;
  t.hi = last * t.step;
  // Counted, not stepped by k += 1.0, so no input can make this loop stall;
  // the cap only matters for non-finite ranges, which get no ticks.
  const double count = last - first;
  if (!(count >= 0.0 && count <= 1000.0)) {
    t.lo = lo;
    t.hi = hi;
    t.step = hi - lo;
    return t;
  }
  for (int k = 0; k <= static_cast<int>(count); ++k) t.values.push_back((first + k) * t.step);
  return t;
}

LogTicks log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !(hi > 0.0) || !std::isfinite(lo) || !std::isfinite(hi)) {
    return LogTicks{1.0, 10.0, {1.0, 2.0, 5.0, 10.0}};
  }
  LogTicks t;
  if (hi < lo) std::swap(lo, hi);
  // A tiny tolerance keeps an exact power of ten (1000) from opening a
  // decade of its own below or above.
  int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (last <= first) last = first + 1;
  first = std::max(first, -300);
  last = std::min(last, 300);
  t.lo = std::pow(10.0, first);
  t.hi = std::pow(10.0, last);
  for (int d = first; d <= last; ++d) {
    const double decade = std::pow(10.0, d);
    for (const double m : {1.0, 2.0, 5.0}) {
      if (d == last && m > 1.0) break;
      t.values.push_back(m * decade);
    }
  }
  return t;
}

std::string tick_label(double v, double step) {
  int decimals = 0;
  if (step < 1.0) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  decimals = std::clamp(decimals, 0, 9);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

void draw_frame(SvgDoc& doc, const PlotFrame& frame, const PlotArea& area) {
  TextStyle title;
  title.size = kTitleFont;
  title.bold = true;
  title.anchor = TextAnchor::kMiddle;
  svg_text(doc, {frame.width / 2.0, 30.0}, frame.title, title);

  TextStyle label;
  label.size = kLabelFont;
  label.anchor = TextAnchor::kMiddle;
  svg_text(doc, {(area.left + area.right) / 2.0, frame.height - 14.0}, frame.x_label, label);
  label.rotate = -90.0;
  svg_text(doc, {20.0, (area.top + area.bottom) / 2.0}, frame.y_label, label);

  StrokeStyle outline;
  outline.colour = kAxisColour;
  svg_rect(doc, area.left, area.top, area.right - area.left, area.bottom - area.top, "none", 1.0, outline);
}

void draw_y_axis(SvgDoc& doc, const PlotArea& area, const LinearScale& y, const Ticks& ticks) {
  StrokeStyle grid;
  grid.colour = kGridColour;
  StrokeStyle tick;
  tick.colour = kAxisColour;
  TextStyle text;
  text.size = kTickFont;
  text.anchor = TextAnchor::kEnd;
  for (const double v : ticks.values) {
    const double py = scale_px(y, v);
    svg_line(doc, {area.left, py}, {area.right, py}, grid);
    svg_line(doc, {area.left - 5.0, py}, {area.left, py}, tick);
    svg_text(doc, {area.left - 8.0, py + 4.0}, tick_label(v, ticks.step), text);
  }
}

void draw_x_axis(SvgDoc& doc, const PlotArea& area, const LinearScale& x, const Ticks& ticks) {
  StrokeStyle grid;
  grid.colour = kGridColour;
  StrokeStyle tick;
  tick.colour = kAxisColour;
  TextStyle text;
  text.size = kTickFont;
  text.anchor = TextAnchor::kMiddle;
  for (const double v : ticks.values) {
    if (v < x.lo - 1e-9 || v > x.hi + 1e-9) continue;
    const double px = scale_px(x, v);
    svg_line(doc, {px, area.top}, {px, area.bottom}, grid);
    svg_line(doc, {px, area.bottom}, {px, area.bottom + 5.0}, tick);
    svg_text(doc, {px, area.bottom + 19.0}, tick_label(v, ticks.step), text);
  }
}

void draw_x_categories(SvgDoc& doc, const PlotArea& area, const std::vector<std::string>& labels,
                       const std::vector<double>& centres, bool rotate) {
  TextStyle text;
  text.size = kTickFont;
  text.anchor = rotate ? TextAnchor::kEnd : TextAnchor::kMiddle;
  text.rotate = rotate ? -55.0 : 0.0;
  StrokeStyle tick;
  tick.colour = kAxisColour;
  for (std::size_t i = 0; i < labels.size() && i < centres.size(); ++i) {
    svg_line(doc, {centres[i], area.bottom}, {centres[i], area.bottom + 5.0}, tick);
    const double y = area.bottom + (rotate ? 14.0 : 19.0);
    svg_text(doc, {centres[i] + (rotate ? 4.0 : 0.0), y}, labels[i], text);
  }
}

void draw_legend(SvgDoc& doc, const PlotArea& area, const std::vector<LegendEntry>& entries) {
  const double x = area.right + 16.0;
  TextStyle text;
  text.size = kLegendFont;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double y = area.top + 10.0 + static_cast<double>(i) * kLegendRow;
    StrokeStyle line;
    line.colour = e.colour;
    line.width = 3.0;
    switch (e.mark) {
      case LegendMark::kSwatch: svg_rect(doc, x, y - 7.0, 18.0, 14.0, e.colour, 1.0, StrokeStyle{"#ffffff", 0.0, "", 1.0}); break;
      case LegendMark::kLine: svg_line(doc, {x, y}, {x + 20.0, y}, line); break;
      case LegendMark::kDashedLine:
        line.width = 1.5;
        line.dash = "6 4";
        svg_line(doc, {x, y}, {x + 20.0, y}, line);
        break;
      case LegendMark::kDot: svg_circle(doc, {x + 9.0, y}, 4.5, e.colour, StrokeStyle{"#ffffff", 0.0, "", 1.0}); break;
    }
    svg_text(doc, {x + 26.0, y + 4.5}, e.label, text);
  }
}

double log_scale_px(const PlotArea& area, const LogTicks& ticks, double v) {
  const double a = std::log10(ticks.lo), b = std::log10(ticks.hi);
  if (!(v > 0.0) || b == a) return (area.left + area.right) / 2.0;
  return area.left + (std::log10(v) - a) / (b - a) * (area.right - area.left);
}

void draw_log_x_axis(SvgDoc& doc, const PlotArea& area, const LogTicks& ticks) {
  StrokeStyle grid;
  grid.colour = kGridColour;
  StrokeStyle decade_grid;
  decade_grid.colour = "#c8c8c8";
  StrokeStyle tick;
  tick.colour = kAxisColour;
  TextStyle text;
  text.size = kTickFont;
  text.anchor = TextAnchor::kMiddle;
  // Labels at the decades and, when few decades leave room, at 2 and 5.
  const int decades = static_cast<int>(std::lround(std::log10(ticks.hi / ticks.lo)));
  for (const double v : ticks.values) {
    const double px = log_scale_px(area, ticks, v);
    const double mantissa = v / std::pow(10.0, std::floor(std::log10(v) + 1e-9));
    const bool decade = std::fabs(mantissa - 1.0) < 1e-6;
    svg_line(doc, {px, area.top}, {px, area.bottom}, decade ? decade_grid : grid);
    svg_line(doc, {px, area.bottom}, {px, area.bottom + 5.0}, tick);
    if (decade || decades <= 3) svg_text(doc, {px, area.bottom + 19.0}, tick_label(v, v >= 1.0 ? 1.0 : v), text);
  }
}

void draw_no_data(SvgDoc& doc, const PlotArea& area, const std::string& why) {
  TextStyle text;
  text.size = 16.0;
  text.anchor = TextAnchor::kMiddle;
  text.colour = "#777777";
  svg_text(doc, {(area.left + area.right) / 2.0, (area.top + area.bottom) / 2.0}, why, text);
}

}  // namespace nasdqn_app
