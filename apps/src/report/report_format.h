// Number and text formatting shared by the report's writers. Two kinds of
// numbers: machine-read ones (CSV, JSON: %.9g, enough for an exact float and
// close to a double) and human-read ones (tables, claim lines: four
// significant digits, "n/a" for missing).
#pragma once

#include <string>

namespace nasdqn_app {

// Human-read: 4 significant digits; whole numbers from 1000 up without an
// exponent ("1523" rather than "1.523e+03"); "n/a" for NaN/inf.
std::string fmt_num(double v);

// "177.5 ± 3.2"; only the mean when std is missing (one run).
std::string fmt_pm(double mean, double std);

// "[170.1, 184.9]" or "n/a".
std::string fmt_interval(double lo, double hi);

// "0.67"; "n/a" for NaN.
std::string fmt_prob(double p);

// "3.1×"; "n/a" for NaN.
std::string fmt_ratio(double r);

// A fraction as a percentage with 3 significant digits: "0.0123%".
std::string fmt_percent(double fraction);

// A number written with %.9g (config.json's floats) in the shortest form
// that reads back as the same float: "9.80000019" -> "9.8",
// "0.00100000005" -> "0.001". Text that is not a decimal fraction (whole
// numbers, names, lists) comes back unchanged.
std::string shortest_float_text(const std::string& text);
// Machine-read: %.9g, empty for NaN/inf (an empty CSV cell = no value).
std::string csv_number(double v);

// A CSV field, quoted (RFC 4180) only when it holds , " CR or LF.
std::string csv_field(const std::string& text);

// HTML text and attribute escaping (& < > " '; a control character other
// than tab and newline becomes '?'), the same as svg_escape.
std::string html_escape(const std::string& text);

// A Markdown table cell: '|' escaped, newlines as spaces.
std::string md_cell(const std::string& text);

}  // namespace nasdqn_app
