#include "common/text_parse.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace nasdqn_app {

bool parse_u64(const std::string& text, std::uint64_t* out) {
  if (text.empty() || text[0] == '-' || text[0] == '+' || text[0] == ' ') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end == nullptr || *end != '\0') return false;
  *out = static_cast<std::uint64_t>(v);
  return true;
}

bool parse_u32(const std::string& text, std::uint32_t* out) {
  std::uint64_t v = 0;
  if (!parse_u64(text, &v) || v > 0xFFFFFFFFull) return false;
  *out = static_cast<std::uint32_t>(v);
  return true;
}

bool parse_f32(const std::string& text, float* out) {
  if (text.empty() || text[0] == ' ') return false;
  errno = 0;
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (end == nullptr || *end != '\0' || end == text.c_str()) return false;
  *out = v;
  return true;
}

bool parse_number_line(const std::string& line, std::vector<float>* out) {
  out->clear();
  std::string item;
  const auto flush = [&]() {
    if (item.empty()) return true;
    float v = 0.0f;
    if (!parse_f32(item, &v)) return false;
    out->push_back(v);
    item.clear();
    return true;
  };
  for (const char c : line) {
    if (c == ' ' || c == '\t' || c == ',') {
      if (!flush()) return false;
    } else {
      item.push_back(c);
    }
  }
  return flush();
}

bool parse_bool(const std::string& text, bool* out) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") { *out = true; return true; }
  if (text == "false" || text == "0" || text == "no" || text == "off") { *out = false; return true; }
  return false;
}

bool split_list(const std::string& text, std::vector<std::string>* out) {
  out->clear();
  std::string item;
  for (char ch : text) {
    if (ch == ',') {
      if (item.empty()) return false;
      out->push_back(item);
      item.clear();
    } else {
      item += ch;
    }
  }
  if (item.empty()) return false;
  out->push_back(item);
  return true;
}

std::string format_float(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

std::string format_float_short(float v) {
  char buf[32];
  if (v == static_cast<float>(static_cast<long>(v)) && v > -1e7f && v < 1e7f) {
    std::snprintf(buf, sizeof buf, "%ld", static_cast<long>(v));  // 10, not 1e+01
    return buf;
  }
  for (int digits = 1; digits < 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) return buf;
  }
  return format_float(v);
}

}  // namespace nasdqn_app
