// The Markdown writer's tables (report_tables.h md_table) and the one escaper
// the HTML page and the figures share (report_format.h html_escape).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "report/report_format.h"
#include "report/report_tables.h"
#include "svg/svg_canvas.h"

using namespace nasdqn_app;

namespace {

// The alignment row of a Markdown table: its second line.
std::string alignment_row(const std::string& table) {
  const std::size_t first = table.find('\n');
  return table.substr(first + 1, table.find('\n', first + 1) - first - 1);
}

}  // namespace

TEST_CASE("md_table: numbers align right, text left, decided by each column's cells") {
  const std::vector<std::string> header = {"agent", "runs", "B", "P [95% CI]", "dip", "verdict"};
  const std::vector<std::vector<std::string>> rows = {
      {"NAS-DQN", "10", "Fixed small (2x32)", "0.84 [0.63, 0.99]", "-73 [-81, -65]", "not supported"},
      {"Fixed large (4x128)", "10", "NAS-DQN", "0.6 [0.34, 0.86]", "n/a", "supported: 1.49x"},
  };
  CHECK(alignment_row(md_table(header, rows)) == "|---|---:|---|---:|---:|---|");
  // An interval alone is a number too; a bracketed word is not.
  CHECK(alignment_row(md_table({"ci", "note"}, {{"[-14.13, 11.94]", "[sic]"}, {"[0.5, 1]", "[a]"}})) ==
        "|---:|---|");
  // A column of n/a, never or empty cells only is not a number column; with
  // a number among them it is.
  CHECK(alignment_row(md_table({"a", "b"}, {{"x", "n/a"}, {"y", ""}, {"z", "never"}})) == "|---|---|");
  CHECK(alignment_row(md_table({"a", "b"}, {{"x", "583"}, {"y", "never"}})) == "|---|---:|");
  // A number-led row label (a seed) makes the first column numeric too.
  CHECK(alignment_row(md_table({"seed", "text"}, {{"1", "+ok"}, {"2", "-"}})) == "|---:|---|");
  // No rows: every column is text.
  CHECK(alignment_row(md_table({"a", "b"}, {})) == "|---|---|");
}

TEST_CASE("md_table: a pipe in a cell is escaped and a newline becomes a space") {
  const std::string t = md_table({"h"}, {{"a|b\nc"}});
  CHECK(t == "| h |\n|---|\n| a\\|b c |\n");
}

TEST_CASE("html_escape is the figures' escaper: specials and control characters") {
  const std::string text = std::string("<a href=\"x\">&'\x01\x7f\tok\n");
  CHECK(html_escape(text) == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;??\tok\n");
  CHECK(html_escape(text) == svg_escape(text));
}
