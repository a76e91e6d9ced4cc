// The run-file parsers' shared pieces (text_fields.h): lines and the torn
// tail, the strict number readers, a field shown in a warning.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "report/text_fields.h"

using namespace nasdqn_app;

TEST_CASE("split_lines: complete lines, one CR dropped, the torn tail apart") {
  const TextLines t = split_lines("a\r\nb\n\r\r\nc");
  CHECK(t.lines == std::vector<std::string>{"a", "b", "\r"});
  CHECK(t.torn == "c");
  CHECK(split_lines("").lines.empty());
  CHECK(split_lines("").torn.empty());
  CHECK(split_lines("\n").lines == std::vector<std::string>{""});
  CHECK(split_lines("x\n").torn.empty());
  CHECK(split_fields("", ',') == std::vector<std::string>{""});
  CHECK(split_fields("a,,b,", ',') == std::vector<std::string>{"a", "", "b", ""});
}

TEST_CASE("parse_number_text: what %.9g writes, nothing else") {
  double v = 0.0;
  for (const char* good : {"0", "-0", "12", "-3.5", "1.25e-7", "1E+30", "5.", "7e0", "nan", "-nan", "NaN", "inf",
                           "-Inf", "infinity", "1e-400"}) {
    INFO(good);
    CHECK(parse_number_text(good, &v));
  }
  CHECK((parse_number_text("-2.5e1", &v) && v == -25.0));
  CHECK((parse_number_text("-inf", &v) && v == -HUGE_VAL));
  for (const char* bad : {"", " 1", "1 ", "+", "-", ".5", "1e", "1e+", "0x10", "1,5", "nan(1)", "in", "infinit",
                          "1e999", "-1e999", "1..2", "1e5.5", "--1"}) {
    INFO(bad);
    CHECK_FALSE(parse_number_text(bad, &v));
  }
  CHECK_FALSE(parse_number_text(std::string("1\0", 2), &v));
}

TEST_CASE("parse_whole_text: canonical decimal within a bound") {
  unsigned long long v = 0;
  CHECK((parse_whole_text("0", 10, &v) && v == 0));
  CHECK((parse_whole_text("18446744073709551", ~0ull, &v) && v == 18446744073709551ull));
  CHECK((parse_whole_text("9999999999999999999", ~0ull, &v) && v == 9999999999999999999ull));
  for (const char* bad : {"", "01", "+1", "-1", "1e3", "1.0", " 1", "11", "99999999999999999999"}) {
    INFO(bad);
    CHECK_FALSE(parse_whole_text(bad, 10, &v));
  }
}

TEST_CASE("quoted_field: printable, short") {
  CHECK(quoted_field("abc") == "'abc'");
  CHECK(quoted_field(std::string("a\0b\n'\xff", 6)) == "'a?b" + std::string(3, '?') + "'");
  CHECK(quoted_field(std::string(30, 'x')) == "'" + std::string(24, 'x') + "...'");
  CHECK(count_of(1, "line", "lines") == "1 line");
  CHECK(count_of(0, "line", "lines") == "0 lines");
}
