#include "svg/svg_canvas.h"

#include <cmath>
#include <cstdio>

namespace nasdqn_app {
namespace {

const char* anchor_name(TextAnchor a) {
  switch (a) {
    case TextAnchor::kStart: return "start";
    case TextAnchor::kMiddle: return "middle";
    case TextAnchor::kEnd: return "end";
  }
  return "start";
}

std::string stroke_attrs(const StrokeStyle& s) {
  std::string out = " stroke=\"" + svg_escape(s.colour) + "\" stroke-width=\"" + svg_num(s.width) + "\"";
  if (!s.dash.empty()) out += " stroke-dasharray=\"" + svg_escape(s.dash) + "\"";
  if (s.opacity < 1.0) out += " stroke-opacity=\"" + svg_num(s.opacity) + "\"";
  return out;
}

std::string points_attr(const std::vector<SvgPoint>& points) {
  std::string out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out += ' ';
    out += svg_num(points[i].x) + "," + svg_num(points[i].y);
  }
  return out;
}

}  // namespace

std::string svg_document(const SvgDoc& doc) {
  const std::string w = svg_num(doc.width);
  const std::string h = svg_num(doc.height);
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
                    "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  out += "<title>" + svg_escape(doc.title) + "</title>\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n";
  out += doc.body;
  out += "</svg>\n";
  return out;
}

std::string svg_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7F) {
          out.push_back('?');
        } else {
          out.push_back(c);
        }
    }
  }
  return out;
}

std::string svg_num(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

void svg_line(SvgDoc& doc, SvgPoint a, SvgPoint b, const StrokeStyle& stroke) {
  doc.body += "<line x1=\"" + svg_num(a.x) + "\" y1=\"" + svg_num(a.y) + "\" x2=\"" + svg_num(b.x) +
              "\" y2=\"" + svg_num(b.y) + "\"" + stroke_attrs(stroke) + "/>\n";
}

void svg_polyline(SvgDoc& doc, const std::vector<SvgPoint>& points, const StrokeStyle& stroke) {
  if (points.empty()) return;
  doc.body += "<polyline fill=\"none\" stroke-linejoin=\"round\" points=\"" + points_attr(points) + "\"" +
              stroke_attrs(stroke) + "/>\n";
}

void svg_rect(SvgDoc& doc, double x, double y, double w, double h, const std::string& fill,
              double fill_opacity, const StrokeStyle& stroke) {
  doc.body += "<rect x=\"" + svg_num(x) + "\" y=\"" + svg_num(y) + "\" width=\"" + svg_num(w < 0 ? 0 : w) +
              "\" height=\"" + svg_num(h < 0 ? 0 : h) + "\" fill=\"" + svg_escape(fill) + "\"";
  if (fill_opacity < 1.0) doc.body += " fill-opacity=\"" + svg_num(fill_opacity) + "\"";
  if (stroke.width > 0.0) doc.body += stroke_attrs(stroke);
  doc.body += "/>\n";
}

void svg_polygon(SvgDoc& doc, const std::vector<SvgPoint>& points, const std::string& fill,
                 double fill_opacity) {
  if (points.size() < 3) return;
  doc.body += "<polygon points=\"" + points_attr(points) + "\" fill=\"" + svg_escape(fill) +
              "\" fill-opacity=\"" + svg_num(fill_opacity) + "\" stroke=\"none\"/>\n";
}

void svg_circle(SvgDoc& doc, SvgPoint c, double r, const std::string& fill, const StrokeStyle& stroke,
                double fill_opacity) {
  doc.body += "<circle cx=\"" + svg_num(c.x) + "\" cy=\"" + svg_num(c.y) + "\" r=\"" + svg_num(r) +
              "\" fill=\"" + svg_escape(fill) + "\"";
  if (fill_opacity < 1.0) doc.body += " fill-opacity=\"" + svg_num(fill_opacity) + "\"";
  if (stroke.width > 0.0) doc.body += stroke_attrs(stroke);
  doc.body += "/>\n";
}

void svg_text(SvgDoc& doc, SvgPoint at, const std::string& text, const TextStyle& style) {
  std::string attrs = " x=\"" + svg_num(at.x) + "\" y=\"" + svg_num(at.y) + "\" font-size=\"" +
                      svg_num(style.size) + "\" text-anchor=\"" + anchor_name(style.anchor) + "\" fill=\"" +
                      svg_escape(style.colour) + "\"";
  if (style.bold) attrs += " font-weight=\"bold\"";
  if (style.rotate != 0.0) {
    attrs += " transform=\"rotate(" + svg_num(style.rotate) + " " + svg_num(at.x) + " " + svg_num(at.y) + ")\"";
  }
  if (text.find('\n') == std::string::npos) {
    doc.body += "<text" + attrs + ">" + svg_escape(text) + "</text>\n";
    return;
  }
  doc.body += "<text" + attrs + ">";
  std::size_t start = 0;
  bool first = true;
  while (true) {
    const std::size_t nl = text.find('\n', start);
    const std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    doc.body += "<tspan x=\"" + svg_num(at.x) + "\"" + (first ? std::string() : " dy=\"1.2em\"") + ">" +
                svg_escape(line) + "</tspan>";
    first = false;
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  doc.body += "</text>\n";
}

double svg_text_width(const std::string& text, double size) {
  // Count UTF-8 lead bytes only, so a multi-byte character counts once.
  double chars = 0.0;
  for (const char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0u) != 0x80u) chars += 1.0;
  }
  return chars * size * 0.6;
}

}  // namespace nasdqn_app
