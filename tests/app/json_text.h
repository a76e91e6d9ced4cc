// One member of a JSON file (a run.json) as text, for app tests: a string's
// value, or a number or literal as written.
#pragma once

#include <doctest/doctest.h>

#include <string>

#include "cli_harness.h"
#include "report/json_mini.h"

namespace nasdqn_app_test {

inline std::string json_text(const std::string& path, const std::string& key) {
  nasdqn_app::JsonValue v;
  std::string error;
  REQUIRE(nasdqn_app::parse_json(slurp(path), &v, &error));
  const nasdqn_app::JsonValue* m = nasdqn_app::json_member(v, key);
  REQUIRE(m != nullptr);
  return m->kind == nasdqn_app::JsonKind::kString ? m->text : nasdqn_app::json_display_text(*m);
}

}  // namespace nasdqn_app_test
