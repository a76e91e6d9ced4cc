// json_mini: the strict reader and the literal writers.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "report/json_mini.h"

using namespace nasdqn_app;

TEST_CASE("json_mini accepts valid JSON and rejects what is not") {
  JsonValue v;
  std::string error;
  CHECK(parse_json("{\"a\": [1, -2.5e3, true, null, \"x\\u00e9\\ud83d\\ude00\"], \"b\": {}}", &v, &error));
  CHECK(json_member(v, "a")->items[4].text == "x\xc3\xa9\xf0\x9f\x98\x80");
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "01", "1.", "NaN", "[1] 2", "\"\x01\"", "{'a': 1}",
                          "\"\\ud800\""}) {
    INFO(bad);
    CHECK_FALSE(parse_json(bad, &v, &error));
  }
  CHECK(json_number_literal(std::nan("")) == "null");
  CHECK(json_string_literal("a\"b\\\n\x01") == "\"a\\\"b\\\\\\n\\u0001\"");
}
