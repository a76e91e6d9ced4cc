// The small pieces the run-file parsers share: a text cut into complete
// lines and its torn tail, strict readers for the numbers the run loop
// writes, and a field shown safely inside a warning.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace nasdqn_app {

// The lines of a file, each without its '\n' (and without one '\r' before
// it, for a file that went through a CRLF editor). `torn` is the text after
// the last '\n': a line the writer had not finished, never data.
struct TextLines {
  std::vector<std::string> lines;
  std::string torn;
};
TextLines split_lines(const std::string& text);

// Fields between `sep`; "" gives one empty field.
std::vector<std::string> split_fields(const std::string& line, char sep);

// A number as %.9g writes one: [-]digits[.digits][e[+-]digits], or nan,
// inf, infinity (any case, optional sign). Nothing else: no spaces, no hex,
// no "1,5", no trailing text, no overflow to infinity ("1e999").
bool parse_number_text(const std::string& text, double* out);

// A whole number in canonical decimal ("0", "17"; not "017", "+1", "1e3"),
// at most `max`.
bool parse_whole_text(const std::string& text, unsigned long long max, unsigned long long* out);

// 'text' for a warning: bytes outside printable ASCII shown as '?', cut
// after 24 characters, so that a damaged field cannot garble the report.
std::string quoted_field(const std::string& text);

// "1 later line", "3 later lines".
std::string count_of(std::size_t n, const char* singular, const char* plural);

}  // namespace nasdqn_app
