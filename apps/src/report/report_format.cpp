#include "report/report_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "svg/svg_canvas.h"

namespace nasdqn_app {

std::string fmt_num(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[48];
  if (std::fabs(v) >= 1000.0 && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::string fmt_pm(double mean, double std) {
  if (!std::isfinite(mean)) return "n/a";
  if (!std::isfinite(std)) return fmt_num(mean);
  return fmt_num(mean) + " \u00b1 " + fmt_num(std);
}

std::string fmt_interval(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "n/a";
  return "[" + fmt_num(lo) + ", " + fmt_num(hi) + "]";
}

std::string fmt_prob(double p) {
  if (!std::isfinite(p)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", p);
  return buf;
}

std::string fmt_ratio(double r) {
  if (!std::isfinite(r)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, r >= 100.0 ? "%.0f" : "%.2f", r);
  return std::string(buf) + "\u00d7";
}

std::string fmt_percent(double fraction) {
  if (!std::isfinite(fraction)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g%%", fraction * 100.0);
  return buf;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// HTML text and attribute values need exactly what the figures' XML needs
// (the five specials, and no control characters), so one escaper serves both.
std::string html_escape(const std::string& text) { return svg_escape(text); }

std::string md_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string shortest_float_text(const std::string& text) {
  if (text.empty() || text.find_first_of(".eE") == std::string::npos) return text;
  char* end = nullptr;
  const float f = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(f)) return text;
  char buf[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
    if (std::strtof(buf, nullptr) == f) return buf;
  }
  return text;
}

}  // namespace nasdqn_app
