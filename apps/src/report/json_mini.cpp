#include "report/json_mini.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace nasdqn_app {
namespace {

// Deep enough for anything we write; bounded so a hostile file cannot
// exhaust the stack through recursion.
constexpr int kMaxDepth = 64;

struct Parser {
  explicit Parser(const std::string& text) : s(text) {}

  const std::string& s;
  std::size_t pos = 0;
  std::string error;

  bool fail(const std::string& what) {
    if (error.empty()) {
      std::size_t line = 1, column = 1;
      for (std::size_t i = 0; i < pos && i < s.size(); ++i) {
        if (s[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      error = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
    }
    return false;
  }

  bool at_end() const { return pos >= s.size(); }
  char peek() const { return at_end() ? '\0' : s[pos]; }

  void skip_space() {
    while (!at_end() && (s[pos] == ' ' || s[pos] == '\t' || s[pos] == '\n' || s[pos] == '\r')) ++pos;
  }

  bool literal(const char* word, JsonValue* out, JsonKind kind, bool value) {
    std::size_t n = 0;
    while (word[n] != '\0') ++n;
    if (s.compare(pos, n, word) != 0) return fail("invalid literal");
    pos += n;
    out->kind = kind;
    out->boolean = value;
    return true;
  }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }

  bool number(JsonValue* out) {
    const std::size_t start = pos;
    if (peek() == '-') ++pos;
    if (peek() == '0') {
      ++pos;
    } else if (is_digit(peek())) {
      while (is_digit(peek())) ++pos;
    } else {
      return fail("invalid number");
    }
    if (peek() == '.') {
      ++pos;
      if (!is_digit(peek())) return fail("digit expected after '.'");
      while (is_digit(peek())) ++pos;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos;
      if (peek() == '+' || peek() == '-') ++pos;
      if (!is_digit(peek())) return fail("digit expected in exponent");
      while (is_digit(peek())) ++pos;
    }
    out->kind = JsonKind::kNumber;
    out->text = s.substr(start, pos - start);
    // The grammar above already accepted the token, so strtod reads all of
    // it; out-of-range values become +-HUGE_VAL, which we keep as written.
    out->number = std::strtod(out->text.c_str(), nullptr);
    return true;
  }

  int hex_digit(char c) const {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  bool hex4(std::uint32_t* out) {
    if (pos + 4 > s.size()) return fail("truncated \\u escape");
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      const int d = hex_digit(s[pos + static_cast<std::size_t>(i)]);
      if (d < 0) return fail("invalid \\u escape");
      v = v * 16u + static_cast<std::uint32_t>(d);
    }
    pos += 4;
    *out = v;
    return true;
  }

  static void append_utf8(std::uint32_t cp, std::string* out) {
    if (cp < 0x80) {
      out->push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out->push_back(static_cast<char>(0xC0u | (cp >> 6)));
      out->push_back(static_cast<char>(0x80u | (cp & 0x3Fu)));
    } else if (cp < 0x10000) {
      out->push_back(static_cast<char>(0xE0u | (cp >> 12)));
      out->push_back(static_cast<char>(0x80u | ((cp >> 6) & 0x3Fu)));
      out->push_back(static_cast<char>(0x80u | (cp & 0x3Fu)));
    } else {
      out->push_back(static_cast<char>(0xF0u | (cp >> 18)));
      out->push_back(static_cast<char>(0x80u | ((cp >> 12) & 0x3Fu)));
      out->push_back(static_cast<char>(0x80u | ((cp >> 6) & 0x3Fu)));
      out->push_back(static_cast<char>(0x80u | (cp & 0x3Fu)));
    }
  }

  bool string(std::string* out) {
    ++pos;  // opening quote
    out->clear();
    while (true) {
      if (at_end()) return fail("unterminated string");
      const char c = s[pos];
      if (c == '"') {
        ++pos;
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in string");
      if (c != '\\') {
        out->push_back(c);
        ++pos;
        continue;
      }
      ++pos;
      if (at_end()) return fail("unterminated escape");
      const char e = s[pos++];
      switch (e) {
        case '"': out->push_back('"'); break;
        case '\\': out->push_back('\\'); break;
        case '/': out->push_back('/'); break;
        case 'b': out->push_back('\b'); break;
        case 'f': out->push_back('\f'); break;
        case 'n': out->push_back('\n'); break;
        case 'r': out->push_back('\r'); break;
        case 't': out->push_back('\t'); break;
        case 'u': {
          std::uint32_t cp = 0;
          if (!hex4(&cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            // A high surrogate must be followed by an escaped low one.
            if (s.compare(pos, 2, "\\u") != 0) return fail("unpaired surrogate");
            pos += 2;
            std::uint32_t low = 0;
            if (!hex4(&low)) return false;
            if (low < 0xDC00 || low > 0xDFFF) return fail("unpaired surrogate");
            cp = 0x10000u + ((cp - 0xD800u) << 10) + (low - 0xDC00u);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            return fail("unpaired surrogate");
          }
          append_utf8(cp, out);
          break;
        }
        default: return fail("invalid escape");
      }
    }
  }

  bool value(JsonValue* out, int depth) {
    if (depth > kMaxDepth) return fail("nesting too deep");
    skip_space();
    if (at_end()) return fail("value expected");
    const char c = peek();
    switch (c) {
      case '{': return object(out, depth);
      case '[': return array(out, depth);
      case '"':
        out->kind = JsonKind::kString;
        return string(&out->text);
      case 't': return literal("true", out, JsonKind::kBool, true);
      case 'f': return literal("false", out, JsonKind::kBool, false);
      case 'n': return literal("null", out, JsonKind::kNull, false);
      default: return number(out);
    }
  }

  bool array(JsonValue* out, int depth) {
    ++pos;
    out->kind = JsonKind::kArray;
    skip_space();
    if (peek() == ']') {
      ++pos;
      return true;
    }
    while (true) {
      JsonValue item;
      if (!value(&item, depth + 1)) return false;
      out->items.push_back(std::move(item));
      skip_space();
      if (peek() == ',') {
        ++pos;
        continue;
      }
      if (peek() == ']') {
        ++pos;
        return true;
      }
      return fail("expected ',' or ']'");
    }
  }

  bool object(JsonValue* out, int depth) {
    ++pos;
    out->kind = JsonKind::kObject;
    skip_space();
    if (peek() == '}') {
      ++pos;
      return true;
    }
    while (true) {
      skip_space();
      if (peek() != '"') return fail("member name expected");
      std::string key;
      if (!string(&key)) return false;
      skip_space();
      if (peek() != ':') return fail("expected ':'");
      ++pos;
      JsonValue member;
      if (!value(&member, depth + 1)) return false;
      out->members.emplace_back(std::move(key), std::move(member));
      skip_space();
      if (peek() == ',') {
        ++pos;
        continue;
      }
      if (peek() == '}') {
        ++pos;
        return true;
      }
      return fail("expected ',' or '}'");
    }
  }
};

void append_compact(const JsonValue& v, std::string* out) {
  switch (v.kind) {
    case JsonKind::kNull: *out += "null"; break;
    case JsonKind::kBool: *out += v.boolean ? "true" : "false"; break;
    case JsonKind::kNumber: *out += v.text; break;
    case JsonKind::kString: *out += json_string_literal(v.text); break;
    case JsonKind::kArray:
      *out += '[';
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (i > 0) *out += ',';
        append_compact(v.items[i], out);
      }
      *out += ']';
      break;
    case JsonKind::kObject:
      *out += '{';
      for (std::size_t i = 0; i < v.members.size(); ++i) {
        if (i > 0) *out += ',';
        *out += json_string_literal(v.members[i].first);
        *out += ':';
        append_compact(v.members[i].second, out);
      }
      *out += '}';
      break;
  }
}

}  // namespace

bool parse_json(const std::string& text, JsonValue* out, std::string* error) {
  Parser p(text);
  JsonValue result;
  bool ok = p.value(&result, 0);
  if (ok) {
    p.skip_space();
    if (!p.at_end()) ok = p.fail("unexpected text after the value");
  }
  if (!ok) {
    if (error != nullptr) *error = p.error;
    return false;
  }
  *out = std::move(result);
  return true;
}

const JsonValue* json_member(const JsonValue& object, const std::string& key) {
  if (object.kind != JsonKind::kObject) return nullptr;
  for (const auto& m : object.members) {
    if (m.first == key) return &m.second;
  }
  return nullptr;
}

bool json_member_number(const JsonValue& object, const std::string& key, double* out) {
  const JsonValue* v = json_member(object, key);
  if (v == nullptr || v->kind != JsonKind::kNumber) return false;
  *out = v->number;
  return true;
}

std::string json_display_text(const JsonValue& value) {
  if (value.kind == JsonKind::kString) return value.text;
  std::string out;
  append_compact(value, &out);
  return out;
}

std::string json_string_literal(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (u < 0x20 || u == 0x7F) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(u));
          out += buf;
        } else {
          out.push_back(c);
        }
    }
  }
  out += '"';
  return out;
}

std::string json_number_literal(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  return buf;
}

std::string json_exact_number_literal(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

}  // namespace nasdqn_app
