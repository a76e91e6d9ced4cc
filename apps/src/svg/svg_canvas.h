// The drawing primitives the report's SVG figures are made of: one growing
// string of elements, with every coordinate printed at a fixed precision and
// every text escaped, so the same data always gives the same bytes (figures
// can be diffed between runs) and any agent name is safe to print.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nasdqn_app {

struct SvgDoc {
  double width = 800.0;
  double height = 450.0;
  std::string title;   // the root's <title> (tooltip, accessibility)
  std::string body;    // elements appended by the functions below
};

struct SvgPoint {
  double x = 0.0;
  double y = 0.0;
};

// The complete document: <svg xmlns=... width height viewBox> with a white
// background, <title> and the body. No XML declaration, so the same markup
// can be inlined into HTML as is.
std::string svg_document(const SvgDoc& doc);

// XML text/attribute escaping (& < > " '); control characters XML 1.0
// forbids become '?'.
std::string svg_escape(const std::string& text);

// A coordinate or length: two decimals, trailing zeros and "-0" removed.
std::string svg_num(double v);

struct StrokeStyle {
  std::string colour = "#222222";
  double width = 1.0;
  std::string dash;        // stroke-dasharray, "" for solid
  double opacity = 1.0;
};

void svg_line(SvgDoc& doc, SvgPoint a, SvgPoint b, const StrokeStyle& stroke);
void svg_polyline(SvgDoc& doc, const std::vector<SvgPoint>& points, const StrokeStyle& stroke);

// Filled rectangle; stroke.width 0 draws no outline.
void svg_rect(SvgDoc& doc, double x, double y, double w, double h, const std::string& fill,
              double fill_opacity, const StrokeStyle& stroke);
void svg_polygon(SvgDoc& doc, const std::vector<SvgPoint>& points, const std::string& fill,
                 double fill_opacity);
// fill_opacity below 1 lets many overlapping points show how many they are.
void svg_circle(SvgDoc& doc, SvgPoint c, double r, const std::string& fill, const StrokeStyle& stroke,
                double fill_opacity = 1.0);

enum class TextAnchor { kStart, kMiddle, kEnd };

struct TextStyle {
  double size = 12.0;         // px; the report never goes below 12
  TextAnchor anchor = TextAnchor::kStart;
  bool bold = false;
  double rotate = 0.0;        // degrees about the anchor point
  std::string colour = "#222222";
};

// Text at (x, y) = baseline position; '\n' starts a new line (tspans 1.2em
// apart).
void svg_text(SvgDoc& doc, SvgPoint at, const std::string& text, const TextStyle& style);

// Rough rendered width of a single line at `size` px in a sans-serif font,
// for layout only (legend columns, label clearance).
double svg_text_width(const std::string& text, double size);

}  // namespace nasdqn_app
