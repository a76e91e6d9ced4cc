// A small strict JSON reader and the two literal writers the report needs.
//
// Why our own: the host app uses the C++17 standard library only, and what
// it reads (run.json, config.json) are flat objects written by our own run
// loop. The parser is nevertheless complete and strict (RFC 8259 grammar,
// nesting depth limit, no trailing garbage) so the report tests can use it
// to prove that summary.json is valid JSON.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace nasdqn_app {

enum class JsonKind { kNull, kBool, kNumber, kString, kArray, kObject };

struct JsonValue {
  JsonKind kind = JsonKind::kNull;
  bool boolean = false;
  double number = 0.0;
  // kString: the decoded string (UTF-8). kNumber: the number exactly as
  // written, so config values are shown the way the run wrote them.
  std::string text;
  std::vector<JsonValue> items;                               // kArray
  std::vector<std::pair<std::string, JsonValue>> members;     // kObject, file order
};

// Parses one complete JSON text. On failure returns false and says where
// ("line 3, column 7: expected ':'").
bool parse_json(const std::string& text, JsonValue* out, std::string* error);

// The first member named `key` of an object, or nullptr.
const JsonValue* json_member(const JsonValue& object, const std::string& key);

// A member's value as a number, when it is one (nullptr-safe).
bool json_member_number(const JsonValue& object, const std::string& key, double* out);

// A scalar shown as plain text: strings as decoded, numbers as written,
// true/false/null; arrays and objects as compact JSON.
std::string json_display_text(const JsonValue& value);

// "..." with every character JSON requires escaped (and all other control
// characters as \u00XX); bytes >= 0x80 pass through as UTF-8.
std::string json_string_literal(const std::string& text);

// %.9g for finite values; null for NaN and infinities (JSON has neither).
std::string json_number_literal(double value);

// %.17g, which reads back as the same double: for numbers that are read
// back and computed on (summary.json's per-run metrics, summary_parse.h).
std::string json_exact_number_literal(double value);

}  // namespace nasdqn_app
