// The files of one run against each other (check_run_consistency), and the
// readers on disk: read_run gives the parsers' result for damaged files,
// and build_report lists every warning, naming file and line, in its
// outputs.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "report/json_mini.h"
#include "report/report.h"
#include "report/run_reader.h"
#include "common/run_files.h"
#include "text_files.h"

using namespace nasdqn_app;
using nasdqn_app_test::read_text;
using nasdqn_app_test::write_text;
namespace fs = std::filesystem;

namespace {

DecisionRow decision(unsigned update, unsigned episode, const char* previous, const char* chosen, bool switched) {
  DecisionRow d;
  d.update = update;
  d.episode = episode;
  d.previous = previous;
  d.chosen = chosen;
  d.switched = switched;
  return d;
}

// 20 episodes; a switch 2x32-relu -> 3x64-tanh after episode 10 and an
// update that kept 3x64-tanh after episode 20.
RunData consistent_run() {
  RunData run;
  run.agent = "nas";
  run.seed = 1;
  run.has_episodes = run.has_decisions = run.has_run_json = true;
  for (int e = 1; e <= 20; ++e) {
    run.returns.push_back(e);
    run.arch.push_back(e <= 10 ? "2x32-relu" : "3x64-tanh");
  }
  run.decisions = {decision(1, 10, "2x32-relu", "3x64-tanh", true), decision(2, 20, "3x64-tanh", "3x64-tanh", false)};
  run.summary.switches = 1.0;
  return run;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

}  // namespace

TEST_CASE("consistency: files that agree give no warning") {
  RunData run = consistent_run();
  check_run_consistency(&run);
  CHECK(run.warnings.empty());

  SUBCASE("a run still writing its files agrees too") {
    RunData partial = consistent_run();
    partial.has_run_json = false;
    partial.returns.resize(15);
    partial.arch.resize(15);
    partial.decisions.resize(1);
    check_run_consistency(&partial);
    CHECK(partial.warnings.empty());
  }
}

TEST_CASE("consistency: an update after the last episode read") {
  RunData run = consistent_run();
  run.returns.resize(18);
  run.arch.resize(18);
  check_run_consistency(&run);
  CHECK(run.warnings ==
        std::vector<std::string>{"nas-seed1: the decisions file has an update after episode 20, the episodes file "
                                 "ends at episode 18"});
}

TEST_CASE("consistency: an episode played by another network than the decisions say") {
  RunData run = consistent_run();
  run.arch[13] = "3x65-tanh";  // a digit changed into another valid one
  check_run_consistency(&run);
  CHECK(run.warnings ==
        std::vector<std::string>{"nas-seed1: episode 14 ran 3x65-tanh, the decisions file says 3x64-tanh"});

  RunData late = consistent_run();
  late.arch[10] = late.arch[11] = "2x32-relu";  // the switch shows two episodes late
  check_run_consistency(&late);
  CHECK(late.warnings == std::vector<std::string>{"nas-seed1: episode 11 ran 2x32-relu, the decisions file says "
                                                  "3x64-tanh (2 episodes disagree)"});
}

TEST_CASE("consistency: run.json's switch count against the decisions") {
  RunData run = consistent_run();
  run.summary.switches = 3.0;
  check_run_consistency(&run);
  CHECK(run.warnings == std::vector<std::string>{"nas-seed1: run.json says 3 switches, the decisions file has 1"});
}

TEST_CASE("damaged files on disk: read_run reads the prefix, the report lists the warnings") {
  const fs::path dir = fs::path(NASDQN_TEST_TMP) / "run_consistency_disk";
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  const std::string stem = run_stem("nas", 1);
  std::string episodes = std::string(kEpisodeCsvHeader) + "\n";
  for (int e = 1; e <= 6; ++e) {
    episodes += std::to_string(e) + "," + std::to_string(10 * e) + ",2,32,relu,0.5,200,0.25,1.250\n";
  }
  // Episode 4's row lost its return and was followed by a torn write.
  episodes.replace(episodes.find("4,40,"), 5, "4,,");
  write_text(episodes_csv_path(dir.string(), stem), episodes + "7,7");
  write_text(decisions_csv_path(dir.string(), stem),
             "update,episode,previous,chosen,switched\n1,3,2x32-relu,2x32-relu,0\n2,6,2x32-relu,2x32-relu,0\n");
  write_text(run_json_path(dir.string(), stem), "{\"agent\": \"nas\", \"seed\": 1, \"episodes_planned\": 6, \"epi");
  write_text(dir / "config.json", "{\"episodes\": 6, \"episodes\": 7}\n");

  const RunData run = read_run(dir.string(), "nas", 1);
  CHECK(run.returns == std::vector<double>{10.0, 20.0, 30.0});
  CHECK(run.decisions.size() == 2);
  CHECK_FALSE(run.has_run_json);
  const std::vector<std::string> expected = {
      "nas-seed1.csv line 5: return '' is not a number; stopped here: this and 3 later lines ignored",
      "nas-seed1-run.json line 1, column 56: unterminated string; ignored",
      "nas-seed1: the decisions file has an update after episode 6, the episodes file ends at episode 3"};
  REQUIRE(run.warnings.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) CHECK(run.warnings[k] == expected[k]);

  std::vector<std::pair<std::string, std::string>> params;
  std::vector<std::string> config_warnings;
  std::string error;
  REQUIRE(read_config_params(dir.string(), &params, &error, &config_warnings));
  CHECK(params.size() == 1);
  CHECK(config_warnings ==
        std::vector<std::string>{"config.json: member 'episodes' appears more than once; the first is used"});

  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);
  const std::string md = read_text(dir / "summary.md");
  CHECK(contains(md, "- config.json: member 'episodes' appears more than once; the first is used\n"));
  for (const std::string& w : expected) CHECK(contains(md, "- " + w + "\n"));
  JsonValue v;
  REQUIRE(parse_json(read_text(dir / "summary.json"), &v, &error));
  const JsonValue* warnings = json_member(v, "warnings");
  REQUIRE(warnings != nullptr);
  REQUIRE_FALSE(warnings->items.empty());
  CHECK(warnings->items[0].text == "config.json: member 'episodes' appears more than once; the first is used");
  CHECK(contains(read_text(dir / "report.html"), "<li>nas-seed1.csv line 5: return &#39;&#39; is not a number"));

  SUBCASE("a config.json that does not parse: the report says so first, with the line") {
    write_text(dir / "config.json", "{\n\"episodes\" 6}\n");
    REQUIRE_MESSAGE(build_report(dir.string(), &error), error);
    REQUIRE(parse_json(read_text(dir / "summary.json"), &v, &error));
    CHECK(json_member(v, "warnings")->items[0].text ==
          "config.json line 2, column 12: expected ':'; parameters not shown");
  }
}

// tests/app/data/run-dir is a real run, also the fuzz targets' seed corpus
// (tests/fuzz), made with
//   nasdqn run --agents nas-fp --seeds 1 --episodes 30 --interval 5 --set env.horizon=50
//     --set dqn.learning_starts=200 --set dqn.batch_size=16 --set dqn.replay_capacity=2000
//     --set space.layers=1,2 --set space.units=8,16 --out DIR
// (config.json, runs/ and policies/ kept). When a format in run_files.h
// changes, make it again.
TEST_CASE("the fixture run directory reads without a warning") {
  const std::string dir = NASDQN_APP_TEST_DATA "/run-dir";
  const RunData run = read_run(dir, "nas-fp", 1);
  CHECK(run.has_episodes);
  CHECK(run.has_decisions);
  CHECK(run.has_run_json);
  CHECK(run.returns.size() == 30);
  CHECK(run.decisions.size() == 6);
  CHECK(run.summary.finished);
  CHECK(run.warnings.empty());
  std::vector<std::pair<std::string, std::string>> params;
  std::vector<std::string> warnings;
  std::string error;
  REQUIRE(read_config_params(dir, &params, &error, &warnings));
  CHECK_FALSE(params.empty());
  CHECK(warnings.empty());
}

TEST_CASE("a file that exists but cannot be read is a warning with the reason, never half read") {
  const fs::path dir = fs::path(NASDQN_TEST_TMP) / "run_consistency_unreadable";
  fs::remove_all(dir);
  // A directory where a file should be: open() succeeds, read() fails.
  fs::create_directories(dir / "runs" / "nas-seed1-run.json");
  fs::create_directories(dir / "config.json");
  const RunData run = read_run(dir.string(), "nas", 1);
  CHECK_FALSE(run.has_run_json);
  REQUIRE(run.warnings.size() == 1);
  CHECK(run.warnings[0] == "read failed on " + dir.string() + "/runs/nas-seed1-run.json: Is a directory; the file is "
                           "ignored");
  std::vector<std::pair<std::string, std::string>> params;
  std::string error;
  CHECK_FALSE(read_config_params(dir.string(), &params, &error));
  CHECK(error == "read failed on " + dir.string() + "/config.json: Is a directory");
}
