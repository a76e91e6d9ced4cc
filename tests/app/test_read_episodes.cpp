// The episodes CSV parser (parse_episodes_text): what a torn, truncated or
// corrupted file gives. The data read is always a prefix of the episodes,
// never a row skipped in the middle, and every problem is one warning that
// names the file and the line.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "report/run_reader.h"
#include "common/run_files.h"

using namespace nasdqn_app;

namespace {

const char* const kFile = "nas-seed1.csv";

// Episode e (1-based) as the run loop writes it: return 10 * e, 2x32-relu.
std::string row(std::size_t e) {
  char line[128];
  std::snprintf(line, sizeof line, "%zu,%.9g,2,32,relu,0.5,200,0.25,1.250\n", e, 10.0 * static_cast<double>(e));
  return line;
}

std::string file_with(std::size_t episodes) {
  std::string text = std::string(kEpisodeCsvHeader) + "\n";
  for (std::size_t e = 1; e <= episodes; ++e) text += row(e);
  return text;
}

RunData parse(const std::string& text) {
  RunData run;
  run.agent = "nas";
  run.seed = 1;
  parse_episodes_text(text, kFile, &run);
  return run;
}

// The returns of episodes 1..n as row() writes them.
std::vector<double> prefix(std::size_t n) {
  std::vector<double> r;
  for (std::size_t e = 1; e <= n; ++e) r.push_back(10.0 * static_cast<double>(e));
  return r;
}

}  // namespace

TEST_CASE("episodes: a complete file is read whole, without warnings") {
  const RunData run = parse(file_with(3));
  CHECK(run.has_episodes);
  CHECK(run.returns == prefix(3));
  CHECK(run.arch == std::vector<std::string>{"2x32-relu", "2x32-relu", "2x32-relu"});
  CHECK(run.warnings.empty());

  SUBCASE("CRLF line ends read the same") {
    std::string crlf;
    for (const char c : file_with(3)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const RunData r = parse(crlf);
    CHECK(r.returns == prefix(3));
    CHECK(r.warnings.empty());
  }
  SUBCASE("blank lines carry nothing") {
    const RunData r = parse(std::string(kEpisodeCsvHeader) + "\n" + row(1) + "\n" + row(2) + "\r\n\n");
    CHECK(r.returns == prefix(2));
    CHECK(r.warnings.empty());
  }
  SUBCASE("a header alone is an empty run, not a problem") {
    const RunData r = parse(file_with(0));
    CHECK(r.has_episodes);
    CHECK(r.returns.empty());
    CHECK(r.warnings.empty());
  }
}

TEST_CASE("episodes: a last line without its newline is a torn write and never data") {
  // Even a tail that looks like a whole row: the writer may have been cut
  // inside the return, leaving a valid but wrong number.
  for (const std::string& tail : {std::string("4,4"), row(4).substr(0, row(4).size() - 1), std::string("\0\0\0", 3)}) {
    const RunData run = parse(file_with(3) + tail);
    CHECK(run.returns == prefix(3));
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == "nas-seed1.csv line 5: incomplete last line (no newline); ignored");
  }
}

TEST_CASE("episodes: reading stops at the first malformed row") {
  // Five episodes; episode 3 (line 4) is damaged as each case says.
  const auto damaged = [](const std::string& bad_row) {
    return std::string(kEpisodeCsvHeader) + "\n" + row(1) + row(2) + bad_row + "\n" + row(4) + row(5);
  };
  struct Case {
    std::string bad_row;
    std::string problem;
  };
  const Case cases[] = {
      {"3,30,2,32", "expected 9 fields, found 4"},
      {"3,30,2,32,relu,0.5,200,0.25,1.250,7", "expected 9 fields, found 10"},
      {"4,30,2,32,relu,0.5,200,0.25,1.250", "episode is '4', expected 3"},
      {"2,30,2,32,relu,0.5,200,0.25,1.250", "episode is '2', expected 3"},
      {"03,30,2,32,relu,0.5,200,0.25,1.250", "episode is '03', expected 3"},
      {"3,3O,2,32,relu,0.5,200,0.25,1.250", "return '3O' is not a number"},
      {"3, 30,2,32,relu,0.5,200,0.25,1.250", "return ' 30' is not a number"},
      {"3,,2,32,relu,0.5,200,0.25,1.250", "return '' is not a number"},
      {"3,1e999,2,32,relu,0.5,200,0.25,1.250", "return '1e999' is not a number"},
      {"3,0x1e,2,32,relu,0.5,200,0.25,1.250", "return '0x1e' is not a number"},
      {"3,nan(1),2,32,relu,0.5,200,0.25,1.250", "return 'nan(1)' is not a number"},
      {std::string("3,3\0,2,32,relu,0.5,200,0.25,1.250", 33), "return '3?' is not a number"},
      {"3,30,0,32,relu,0.5,200,0.25,1.250", "layers '0' is not 1..8"},
      {"3,30,9,32,relu,0.5,200,0.25,1.250", "layers '9' is not 1..8"},
      {"3,30,2,1025,relu,0.5,200,0.25,1.250", "units '1025' is not 1..1024"},
      {"3,30,2,99999999999999999999,relu,0.5,200,0.25,1.250", "units '99999999999999999999' is not 1..1024"},
      {"3,30,2,32,sigmoid,0.5,200,0.25,1.250", "activation 'sigmoid' is not relu, tanh or leaky_relu"},
      {"3,30,2,32,relu\r,0.5,200,0.25,1.250", "activation 'relu?' is not relu, tanh or leaky_relu"},
  };
  for (const Case& c : cases) {
    INFO(c.bad_row);
    const RunData run = parse(damaged(c.bad_row));
    CHECK(run.has_episodes);
    CHECK(run.returns == prefix(2));
    CHECK(run.arch.size() == 2);
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == "nas-seed1.csv line 4: " + c.problem + "; stopped here: this and 2 later lines ignored");
  }

  SUBCASE("the count of later lines includes a torn tail, which gets no warning of its own") {
    const RunData run = parse(damaged("3,x,2,32,relu,0.5,200,0.25,1.250") + "6,6");
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == "nas-seed1.csv line 4: return 'x' is not a number; stopped here: this and 3 later lines "
                             "ignored");
  }
  SUBCASE("one later line, and none") {
    const RunData one = parse(file_with(2) + "x\n" + row(3));
    REQUIRE(one.warnings.size() == 1);
    CHECK(one.warnings[0] == "nas-seed1.csv line 4: expected 9 fields, found 1; stopped here: this and 1 later line "
                             "ignored");
    const RunData none = parse(file_with(2) + "4,40,2,32,relu,0.5,200,0.25,1.250\n");
    CHECK(none.returns == prefix(2));
    REQUIRE(none.warnings.size() == 1);
    CHECK(none.warnings[0] == "nas-seed1.csv line 4: episode is '4', expected 3; stopped here: this line ignored");
  }
  SUBCASE("a long damaged field is shown shortened") {
    const RunData run = parse(file_with(2) + "3," + std::string(40, 'z') + ",2,32,relu,0.5,200,0.25,1.250\n");
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == "nas-seed1.csv line 4: return 'zzzzzzzzzzzzzzzzzzzzzzzz...' is not a number; stopped "
                             "here: this line ignored");
  }
}

TEST_CASE("episodes: non-finite returns are kept in place, with one warning") {
  // Dropping them would shift every later episode (run_reader.h).
  std::string text = std::string(kEpisodeCsvHeader) + "\n" + row(1);
  std::size_t e = 2;
  for (const char* r : {"nan", "-nan", "inf", "-inf", "NaN", "Infinity"}) {
    text += std::to_string(e++) + "," + r + ",2,32,relu,0.5,200,0.25,1.250\n";
  }
  const RunData run = parse(text + row(e));
  REQUIRE(run.returns.size() == 8);
  CHECK(run.returns[0] == 10.0);
  CHECK(std::isnan(run.returns[1]));
  CHECK(std::isnan(run.returns[2]));
  CHECK(run.returns[3] == HUGE_VAL);
  CHECK(run.returns[4] == -HUGE_VAL);
  CHECK(std::isnan(run.returns[5]));
  CHECK(run.returns[6] == HUGE_VAL);
  CHECK(run.returns[7] == 80.0);
  REQUIRE(run.warnings.size() == 1);
  CHECK(run.warnings[0] == "nas-seed1.csv: 6 non-finite returns (nan/inf); metrics over them are empty");
}

TEST_CASE("episodes: a file without a usable header gives no episodes") {
  struct Case {
    std::string text;
    std::vector<std::string> warnings;
  };
  const Case cases[] = {
      {"", {"nas-seed1.csv: empty file; episodes ignored"}},
      {"\n", {"nas-seed1.csv: no 'episode' column in the header; episodes ignored"}},
      {"episode,ret",
       {"nas-seed1.csv line 1: incomplete last line (no newline); ignored",
        "nas-seed1.csv: no complete header line; episodes ignored"}},
      {"episode,layers\n1,2\n", {"nas-seed1.csv: no 'return' column in the header; episodes ignored"}},
      {"return,layers\n1,2\n", {"nas-seed1.csv: no 'episode' column in the header; episodes ignored"}},
      {std::string("\0\0\0\n\0\0", 6), {"nas-seed1.csv: no 'episode' column in the header; episodes ignored"}},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const RunData run = parse(c.text);
    CHECK_FALSE(run.has_episodes);
    CHECK(run.returns.empty());
    CHECK(run.warnings == c.warnings);
  }
}

TEST_CASE("episodes: columns are found by name; without layers/units/activation the architecture is unknown") {
  const RunData run = parse("return,episode,note\n5,1,a\n-2.5e1,2,b\n");
  CHECK(run.returns == std::vector<double>{5.0, -25.0});
  CHECK(run.arch == std::vector<std::string>{"", ""});
  CHECK(run.warnings.empty());
  const RunData lrelu = parse("episode,return,layers,units,activation\n1,0,4,128,leaky_relu\n2,0,1,1,tanh\n");
  CHECK(lrelu.arch == std::vector<std::string>{"4x128-lrelu", "1x1-tanh"});
}
