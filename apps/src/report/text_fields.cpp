#include "report/text_fields.h"

#include <cmath>
#include <cstdlib>

namespace nasdqn_app {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equals_lower(const std::string& text, std::size_t from, const char* word) {
  std::size_t k = 0;
  for (; word[k] != '\0'; ++k) {
    if (from + k >= text.size() || lower(text[from + k]) != word[k]) return false;
  }
  return from + k == text.size();
}

// The decimal grammar of %.9g, checked before strtod sees the text:
// strtod alone would also take leading spaces, hex floats and "nan(...)".
bool decimal_grammar(const std::string& t, std::size_t i) {
  const std::size_t digits_from = i;
  while (i < t.size() && is_digit(t[i])) ++i;
  if (i == digits_from) return false;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const std::size_t exponent_from = i;
    while (i < t.size() && is_digit(t[i])) ++i;
    if (i == exponent_from) return false;
  }
  return i == t.size();
}

}  // namespace

TextLines split_lines(const std::string& text) {
  TextLines out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find('\n', start);
    if (at == std::string::npos) break;
    std::string line = text.substr(start, at - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.lines.push_back(std::move(line));
    start = at + 1;
  }
  out.torn = text.substr(start);
  return out;
}

std::vector<std::string> split_fields(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = line.find(sep, start);
    if (at == std::string::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, at - start));
    start = at + 1;
  }
}

bool parse_number_text(const std::string& text, double* out) {
  const std::size_t body = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  const bool special = equals_lower(text, body, "nan") || equals_lower(text, body, "inf") ||
                       equals_lower(text, body, "infinity");
  if (!special && !decimal_grammar(text, body)) return false;
  // The grammar leaves no room for an embedded NUL, so c_str() is the text.
  const double v = std::strtod(text.c_str(), nullptr);
  if (!special && std::isinf(v)) return false;  // overflow: the writer would have printed inf
  *out = v;
  return true;
}

bool parse_whole_text(const std::string& text, unsigned long long max, unsigned long long* out) {
  if (text.empty() || text.size() > 19 || (text.size() > 1 && text[0] == '0')) return false;
  unsigned long long v = 0;
  for (const char c : text) {
    if (!is_digit(c)) return false;
    v = v * 10u + static_cast<unsigned long long>(c - '0');  // 19 digits cannot overflow 64 bits
  }
  if (v > max) return false;
  *out = v;
  return true;
}

std::string quoted_field(const std::string& text) {
  constexpr std::size_t kShown = 24;
  std::string out = "'";
  for (std::size_t k = 0; k < text.size() && k < kShown; ++k) {
    const auto u = static_cast<unsigned char>(text[k]);
    out.push_back(u >= 0x20 && u < 0x7F && text[k] != '\'' ? text[k] : '?');
  }
  if (text.size() > kShown) out += "...";
  return out + "'";
}

std::string count_of(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace nasdqn_app
