// run.json and config.json parsed from their text (parse_run_json_text,
// parse_config_text): a damaged file names the line and column of the
// parse error; a member of the wrong type or with an impossible value is
// ignored with a warning naming it; contradictions are warned about.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "report/run_reader.h"

using namespace nasdqn_app;

namespace {

const char* const kFile = "nas-seed1-run.json";

// run.json as the run loop writes it for a finished 60-episode run, with
// the members in `head` put first: json_member reads the first of a name,
// so they replace the writer's (and a warning names the duplicate).
std::string run_json(const std::string& head = "") {
  return "{" + head + "\"agent\": \"nas\", \"seed\": 1, \"episodes_planned\": 60, \"episodes_done\": 60, "
         "\"interval\": 5, \"finished\": true, \"train_seconds\": 3.833176, \"switch_seconds\": 0.012701, "
         "\"switches\": 9, \"total_steps\": 12000, \"greedy_mean\": 88.3117371, \"greedy_std\": 20.5197334, "
         "\"final_switch\": true, \"greedy_mean_post_update\": 133.653503}\n";
}

RunData parse(const std::string& text) {
  RunData run;
  run.agent = "nas";
  run.seed = 1;
  parse_run_json_text(text, kFile, &run);
  return run;
}

}  // namespace

TEST_CASE("run.json: the writer's file is read whole") {
  const RunData run = parse(run_json());
  CHECK(run.has_run_json);
  CHECK(run.warnings.empty());
  const RunSummaryFile& s = run.summary;
  CHECK(s.episodes_planned == 60.0);
  CHECK(s.episodes_done == 60.0);
  CHECK(s.switches == 9.0);
  CHECK(s.train_seconds == 3.833176);
  CHECK(s.switch_seconds == 0.012701);
  CHECK(s.greedy_mean == 88.3117371);
  CHECK(s.greedy_std == 20.5197334);
  CHECK(s.final_switch);
  CHECK(s.greedy_mean_post_update == 133.653503);
  CHECK(s.finished);
  CHECK(s.has_finished);
}

TEST_CASE("run.json: a file that does not parse names the line and column, and is ignored") {
  struct Case {
    std::string text;
    std::string warning;
  };
  const std::string whole = run_json();
  const Case cases[] = {
      {"", "nas-seed1-run.json line 1, column 1: value expected; ignored"},
      {"\n", "nas-seed1-run.json line 2, column 1: value expected; ignored"},
      {whole.substr(0, 40), "nas-seed1-run.json line 1, column 41: unterminated string; ignored"},
      {whole.substr(0, whole.size() - 2), "nas-seed1-run.json line 1, column 311: expected ',' or '}'; ignored"},
      {"{\n  \"agent\": \"nas\",\n  \"seed\" 1\n}\n", "nas-seed1-run.json line 3, column 10: expected ':'; ignored"},
      {std::string("{\"agent\": \"n\0s\"}", 16), "nas-seed1-run.json line 1, column 13: control character in string; "
                                                   "ignored"},
      {"{\"seed\": NaN}", "nas-seed1-run.json line 1, column 10: invalid number; ignored"},
      {whole + whole, "nas-seed1-run.json line 2, column 1: unexpected text after the value; ignored"},
      {"[1]\n", "nas-seed1-run.json: an array, not a JSON object; ignored"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const RunData run = parse(c.text);
    CHECK_FALSE(run.has_run_json);
    REQUIRE(run.warnings.size() == 1);
    CHECK(run.warnings[0] == c.warning);
  }
}

TEST_CASE("run.json: members of the wrong type or with impossible values are ignored, by name") {
  struct Case {
    std::string head;
    std::string warning;
    double RunSummaryFile::*member;
  };
  const Case cases[] = {
      {"\"episodes_done\": \"60\", ", "episodes_done is a string, not a number; ignored",
       &RunSummaryFile::episodes_done},
      {"\"episodes_done\": -3, ", "episodes_done is '-3', not a whole number >= 0; ignored",
       &RunSummaryFile::episodes_done},
      {"\"switches\": 2.5, ", "switches is '2.5', not a whole number >= 0; ignored", &RunSummaryFile::switches},
      {"\"episodes_planned\": 1e300, ", "episodes_planned is '1e300', not a whole number >= 0; ignored",
       &RunSummaryFile::episodes_planned},
      {"\"train_seconds\": 1e999, ", "train_seconds is '1e999', out of range; ignored", &RunSummaryFile::train_seconds},
      {"\"switch_seconds\": -0.5, ", "switch_seconds is '-0.5', not a number >= 0; ignored",
       &RunSummaryFile::switch_seconds},
      {"\"greedy_std\": -1, ", "greedy_std is '-1', not a number >= 0; ignored", &RunSummaryFile::greedy_std},
      {"\"greedy_mean\": null, ", "greedy_mean is null, not a number; ignored", &RunSummaryFile::greedy_mean},
      {"\"greedy_mean\": [1], ", "greedy_mean is an array, not a number; ignored", &RunSummaryFile::greedy_mean},
  };
  for (const Case& c : cases) {
    INFO(c.head);
    const RunData run = parse(run_json(c.head));
    CHECK(run.has_run_json);
    CHECK(std::isnan(run.summary.*c.member));
    REQUIRE_FALSE(run.warnings.empty());
    CHECK(run.warnings[0] == "nas-seed1-run.json: member '" + c.head.substr(1, c.head.find('"', 1) - 1) +
                                 "' appears more than once; the first is used");
    REQUIRE(run.warnings.size() >= 2);
    CHECK(run.warnings[1] == std::string("nas-seed1-run.json: ") + c.warning);
  }

  SUBCASE("flags") {
    const RunData run = parse("{\"agent\": \"nas\", \"seed\": 1, \"episodes_planned\": 60, \"episodes_done\": 60, "
                              "\"switches\": 0, \"train_seconds\": 1, \"switch_seconds\": 0, \"finished\": \"yes\", "
                              "\"final_switch\": 1}");
    CHECK_FALSE(run.summary.has_finished);
    CHECK_FALSE(run.summary.final_switch);
    CHECK(run.warnings == std::vector<std::string>{
                              "nas-seed1-run.json: final_switch is a number, not true or false; ignored",
                              "nas-seed1-run.json: finished is a string, not true or false; ignored"});
  }
  SUBCASE("missing members") {
    const RunData run = parse("{\"agent\": \"nas\", \"seed\": 1}");
    CHECK(run.has_run_json);
    std::vector<std::string> expected;
    for (const char* m :
         {"episodes_planned", "episodes_done", "switches", "train_seconds", "switch_seconds", "finished"}) {
      expected.push_back(std::string("nas-seed1-run.json: no ") + m + " member");
    }
    CHECK(run.warnings == expected);
  }
}

TEST_CASE("run.json: contradictions are kept and warned about") {
  const RunData more = parse(run_json("\"episodes_done\": 70, "));
  CHECK(more.summary.episodes_done == 70.0);
  CHECK(more.warnings == std::vector<std::string>{
                             "nas-seed1-run.json: member 'episodes_done' appears more than once; the first is used",
                             "nas-seed1-run.json: episodes_done 70 is more than episodes_planned 60",
                             "nas-seed1-run.json: finished is true but episodes_done 70 is not episodes_planned 60"});
  const RunData early = parse(run_json("\"episodes_done\": 50, "));
  CHECK(early.warnings.back() ==
        "nas-seed1-run.json: finished is true but episodes_done 50 is not episodes_planned 60");
  const RunData unfinished = parse(run_json("\"episodes_done\": 50, \"finished\": false, "));
  CHECK(unfinished.warnings.size() == 2);  // the two duplicates only
  const RunData slow = parse(run_json("\"switch_seconds\": 5, "));
  CHECK(slow.warnings.back() == "nas-seed1-run.json: switch_seconds 5 is more than train_seconds 3.833176");
}

TEST_CASE("run.json: the deployed network, its shape checked and its cost against the shape") {
  // A finished run names it (3x64: 3*64 + 64*64 + 64*64 + 64*3 = 8576).
  const RunData named = parse(run_json("\"deployed_arch\": \"3x64-relu\", \"deployed_macs\": 8576, "));
  CHECK(named.warnings.empty());
  CHECK(named.summary.deployed_arch == "3x64-relu");
  CHECK(named.summary.deployed_macs == 8576.0);
  // Files written before run.json named it: unknown, and no warning.
  const RunData old = parse(run_json());
  CHECK(old.summary.deployed_arch.empty());
  CHECK(std::isnan(old.summary.deployed_macs));
  // Not a shape: ignored, by name; the cost alone is kept.
  const RunData bad = parse(run_json("\"deployed_arch\": \"3y64-relu\", \"deployed_macs\": 8576, "));
  CHECK(bad.summary.deployed_arch.empty());
  CHECK(bad.summary.deployed_macs == 8576.0);
  REQUIRE(bad.warnings.size() == 1);
  CHECK(bad.warnings[0] == std::string(kFile) +
                               ": deployed_arch is '3y64-relu', not a network shape such as 3x64-relu; ignored");
  // A cost that is not the shape's: both kept (which is wrong cannot be
  // told), and said.
  const RunData odd = parse(run_json("\"deployed_arch\": \"2x32-relu\", \"deployed_macs\": 8576, "));
  CHECK(odd.summary.deployed_arch == "2x32-relu");
  CHECK(odd.summary.deployed_macs == 8576.0);
  REQUIRE(odd.warnings.size() == 1);
  CHECK(odd.warnings[0] ==
        std::string(kFile) + ": deployed_macs 8576 is not the 1216 multiply-accumulates of 2x32-relu");
}

TEST_CASE("run.json: a file naming another run is ignored") {
  const RunData agent = parse(run_json("\"agent\": \"small\", "));
  CHECK_FALSE(agent.has_run_json);
  CHECK(agent.warnings.back() == "nas-seed1-run.json: agent is 'small', the file name says 'nas'; the file is ignored");
  const RunData seed = parse(run_json("\"seed\": 2, "));
  CHECK_FALSE(seed.has_run_json);
  CHECK(seed.warnings.back() == "nas-seed1-run.json: seed is 2, the file name says 1; the file is ignored");
  CHECK(std::isnan(seed.summary.train_seconds));
}

TEST_CASE("config.json: members in file order; damage is an error naming the line, odd members warnings") {
  using Params = std::vector<std::pair<std::string, std::string>>;
  Params params;
  std::vector<std::string> warnings;
  std::string error;
  REQUIRE(parse_config_text("{\n  \"agents\": \"nas,small\",\n  \"dqn.gamma\": 0.99000001,\n  \"fast\": false\n}\n",
                            "config.json", &params, &warnings, &error));
  CHECK(params == Params{{"agents", "nas,small"}, {"dqn.gamma", "0.99000001"}, {"fast", "false"}});
  CHECK(warnings.empty());

  CHECK_FALSE(parse_config_text("{\n  \"agents\": \"nas\",\n  \"dqn.gamma\" 0.99\n}\n", "config.json", &params,
                                &warnings, &error));
  CHECK(error == "config.json line 3, column 15: expected ':'");
  CHECK(params.empty());
  CHECK_FALSE(parse_config_text("{\n  \"agents\": \"nas\",\n  \"dqn.", "config.json", &params, &warnings, &error));
  CHECK(error == "config.json line 3, column 8: unterminated string");
  CHECK_FALSE(parse_config_text("\"nas\"\n", "config.json", &params, &warnings, &error));
  CHECK(error == "config.json: a string, not a JSON object");

  REQUIRE(parse_config_text("{\"a\": 1, \"b\": [1, 2], \"a\": 2, \"c\": 1e999, \"d\": null, \"a\": 3}", "config.json",
                            &params, &warnings, &error));
  CHECK(params == Params{{"a", "1"}, {"b", "[1,2]"}, {"c", "1e999"}, {"d", "null"}});
  CHECK(warnings == std::vector<std::string>{
                        "config.json: member 'a' appears more than once; the first is used",
                        "config.json: 'b' is an array, not a parameter value; shown as written",
                        "config.json: 'c' is '1e999', out of range; shown as written",
                        "config.json: 'd' is null, not a parameter value; shown as written"});
  // Without a warnings vector the same members, silently (--resume).
  REQUIRE(parse_config_text("{\"a\": 1, \"a\": 2}", "config.json", &params, nullptr, &error));
  CHECK(params == Params{{"a", "1"}});
}
