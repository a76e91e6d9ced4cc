// build_report end to end on a tiny synthetic run directory: every output
// written with the expected numbers, the failure without runs, odd agent
// names. The claim rules are in test_claims.cpp, run-file names in
// test_run_files.cpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "text_files.h"
#include "markup_check.h"
#include "report/json_mini.h"
#include "report/report.h"
#include "report/run_reader.h"
#include "common/run_files.h"

using namespace nasdqn_app;
using markup_check::check_markup;
using markup_check::check_svg;
using markup_check::XmlResult;
namespace fs = std::filesystem;

namespace {

// --- files -----------------------------------------------------------------

using nasdqn_app_test::read_text;
using nasdqn_app_test::write_text;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(NASDQN_TEST_TMP) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  return dir;
}

struct Episode {
  double ret;
  int layers;
  int units;
  const char* activation;
};

void write_episodes(const fs::path& dir, const std::string& agent, unsigned seed, const std::vector<Episode>& eps,
                    const std::string& torn_tail = "") {
  std::string text = std::string(kEpisodeCsvHeader) + "\n";
  char line[256];
  for (std::size_t i = 0; i < eps.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu,%.9g,%d,%d,%s,%.9g,%d,0.25,%.3f\n", i + 1, eps[i].ret, eps[i].layers,
                  eps[i].units, eps[i].activation, 0.5, 200, 1.25);
    text += line;
  }
  write_text(episodes_csv_path(dir.string(), run_stem(agent, seed)), text + torn_tail);
}

void write_decision(const fs::path& dir, const std::string& agent, unsigned seed, unsigned episode,
                    const std::string& previous, const std::string& chosen) {
  std::string row = "1," + std::to_string(episode) + "," + previous + ",81,1,1,0.5,1,0.3," + previous + ",81,0,1," +
                    chosen + "," + (previous == chosen ? "0" : "1") + ",0.95,0.1,0.05,12000,3000";
  // Columns the format gains after these twenty (transfer mode, drift after
  // distillation, ...) are filled with overlap and 0, so the row always
  // matches the header the run loop writes.
  const std::string header = kDecisionCsvHeader;
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (auto n = commas(row); n < commas(header); ++n) row += n == 19 ? ",overlap" : ",0";  // 20: transfer_mode
  write_text(decisions_csv_path(dir.string(), run_stem(agent, seed)), header + "\n" + row + "\n");
}

// `greedy` > 0 adds the final policy's greedy evaluation (mean, std 2.5),
// `deployed` the network the run deploys with its multiply-accumulates.
void write_run_json(const fs::path& dir, const std::string& agent, unsigned seed, double train, double sw,
                    double greedy = 0.0, const std::string& deployed = "", unsigned macs = 0) {
  char greedy_text[160] = "";
  if (greedy > 0.0) std::snprintf(greedy_text, sizeof greedy_text, ", \"greedy_mean\": %.9g, \"greedy_std\": 2.5", greedy);
  if (!deployed.empty()) {
    const std::size_t at = std::strlen(greedy_text);
    std::snprintf(greedy_text + at, sizeof greedy_text - at, ", \"deployed_arch\": \"%s\", \"deployed_macs\": %u",
                  deployed.c_str(), macs);
  }
  char text[512];
  std::snprintf(text, sizeof text,
                "{\"agent\": \"%s\", \"seed\": %u, \"episodes_planned\": 120, \"episodes_done\": 120, "
                "\"interval\": 60, \"finished\": true, \"train_seconds\": %.9g, \"switch_seconds\": %.9g, "
                "\"switches\": 1, \"total_steps\": 24000, \"total_updates\": 23000%s}\n",
                agent.c_str(), seed, train, sw, greedy_text);
  write_text(run_json_path(dir.string(), run_stem(agent, seed)), text);
}

// Two agents x two seeds x 120 episodes, every metric computable by hand:
//   nas 1:   returns 2e (2..240), 2x32-relu then 3x64-tanh from episode 61,
//            which it deploys
//   nas 2:   200 throughout, 4x128-leaky_relu
//   small 1: 100 throughout
//   small 2: 90/110 alternating, no run.json, a torn last line
fs::path make_fixture(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  std::vector<Episode> nas1, nas2, small1, small2;
  for (int e = 1; e <= 120; ++e) {
    nas1.push_back({2.0 * e, e <= 60 ? 2 : 3, e <= 60 ? 32 : 64, e <= 60 ? "relu" : "tanh"});
    nas2.push_back({200.0, 4, 128, "leaky_relu"});
    small1.push_back({100.0, 2, 32, "relu"});
    small2.push_back({e % 2 == 1 ? 90.0 : 110.0, 2, 32, "relu"});
  }
  write_episodes(dir, "nas", 1, nas1);
  write_episodes(dir, "nas", 2, nas2);
  write_episodes(dir, "small", 1, small1);
  write_episodes(dir, "small", 2, small2, "121,10");
  write_decision(dir, "nas", 1, 60, "2x32-relu", "3x64-tanh");
  write_decision(dir, "nas", 2, 60, "4x128-lrelu", "4x128-lrelu");
  write_run_json(dir, "nas", 1, 10.5, 0.25, 187.5, "3x64-tanh", 8576);
  write_run_json(dir, "nas", 2, 12.0, 0.5);
  write_run_json(dir, "small", 1, 8.0, 0.0);
  write_text(dir / "config.json",
             "{\"dqn.gamma\": 0.99, \"episodes\": 120, \"agents\": \"nas,small\", \"seeds\": \"1,2\", "
             "\"note\": \"<b>&amp\", \"fast\": false}\n");
  return dir;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

}  // namespace

TEST_CASE("build_report writes every output with the expected numbers") {
  const fs::path dir = make_fixture("report_basic");
  std::string error;
  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);

  for (const char* f : {"summary.csv", "summary.md", "summary.json", "report.html"}) {
    INFO(f);
    CHECK(fs::is_regular_file(dir / f));
  }
  const std::set<std::string> expected_figures = {
      "learning_curves.svg",    "final_performance.svg",      "episodes_to_threshold.svg",
      "stability.svg",          "compute_cost.svg",           "architecture_frequency.svg", "switch_dip.svg",
      "cost_plane.svg",         "architecture_over_time_nas-seed1.svg", "architecture_over_time_nas-seed2.svg"};
  std::set<std::string> figures;
  for (const auto& entry : fs::directory_iterator(dir / "figures")) figures.insert(entry.path().filename().string());
  CHECK(figures == expected_figures);

  SUBCASE("summary.csv: header and hand-computed rows") {
    const std::vector<std::string> lines = split(read_text(dir / "summary.csv"), '\n');
    REQUIRE(lines.size() == 6);  // header, 4 runs, final newline
    CHECK(lines[0] ==
          "agent,seed,final_mean,final_std,peak,episodes_to_threshold,train_seconds,switch_seconds,greedy_mean,"
          "switches_counted,switch_dip_mean,switch_ratio,switch_recovery_median,switch_never_recovered,"
          "diverged_episode");
    CHECK(lines[5].empty());
    const std::vector<std::string> nas1 = split(lines[1], ',');
    REQUIRE(nas1.size() == 15);
    CHECK(nas1[0] == "nas");
    CHECK(nas1[1] == "1");
    CHECK(std::stod(nas1[2]) == doctest::Approx(141.0));  // mean of 2*(21..120)
    CHECK(std::stod(nas1[3]) == doctest::Approx(2.0 * std::sqrt(9999.0 / 12.0)));
    CHECK(nas1[4] == "240");
    CHECK(nas1[5] == "100");  // 2*(51..100) averages 151
    CHECK(nas1[6] == "10.5");
    CHECK(nas1[7] == "0.25");
    CHECK(nas1[8] == "187.5");  // greedy_mean from run.json
    // The switch after episode 60: before = 2*mean(41..60) = 101, after =
    // 2*mean(61..80) = 141; episode 61 alone (122) is already back.
    CHECK(nas1[9] == "1");
    CHECK(std::stod(nas1[10]) == doctest::Approx(40.0));
    CHECK(std::stod(nas1[11]) == doctest::Approx(141.0 / 101.0));
    CHECK(nas1[12] == "1");
    CHECK(nas1[13] == "0");
    // No greedy evaluation recorded: empty; a decisions file without a
    // switch: 0 counted, the rest empty.
    CHECK(lines[2] == "nas,2,200,0,200,50,12,0.5,,0,,,,,");
    CHECK(lines[3] == "small,1,100,0,100,,8,0,,,,,,,");    // no decisions file: all switch cells empty
    CHECK(lines[4] == "small,2,100,10,110,,,,,,,,,,");  // no run.json: times empty
  }

  SUBCASE("summary.json is valid JSON with the per-agent numbers") {
    JsonValue v;
    std::string why;
    REQUIRE_MESSAGE(parse_json(read_text(dir / "summary.json"), &v, &why), why);
    const JsonValue* agents = json_member(v, "agents");
    REQUIRE(agents != nullptr);
    REQUIRE(agents->items.size() == 2);
    const JsonValue& nas = agents->items[0];
    CHECK(json_member(nas, "agent")->text == "nas");
    const JsonValue* fm = json_member(*json_member(nas, "metrics"), "final_mean");
    REQUIRE(fm != nullptr);
    CHECK(json_member(*fm, "mean")->number == doctest::Approx(170.5));
    CHECK(json_member(*fm, "std")->number == doctest::Approx(std::sqrt(2.0) * 29.5));  // sample std of {141, 200}
    const JsonValue* ci = json_member(*fm, "ci95");
    REQUIRE(ci->items.size() == 2);
    CHECK(ci->items[0].number >= 141.0);
    CHECK(ci->items[1].number <= 200.0);
    CHECK(ci->items[0].number <= 170.5);
    CHECK(ci->items[1].number >= 170.5);
    const JsonValue* greedy = json_member(*json_member(nas, "metrics"), "greedy_mean");
    REQUIRE(greedy != nullptr);
    CHECK(json_member(*greedy, "n")->number == 1.0);
    CHECK(json_member(*greedy, "mean")->number == 187.5);
    const JsonValue& run0 = json_member(v, "runs")->items[0];
    CHECK(json_member(run0, "greedy_std")->number == 2.5);
    CHECK(json_member(json_member(v, "runs")->items[1], "greedy_mean")->kind == JsonKind::kNull);
    const JsonValue& small = agents->items[1];
    CHECK(json_member(small, "p_nas_beats")->number == 1.0);
    CHECK(json_member(small, "reached_threshold")->number == 0.0);
    const JsonValue* ett = json_member(*json_member(small, "metrics"), "episodes_to_threshold");
    CHECK(json_member(*ett, "mean")->kind == JsonKind::kNull);  // never reached: null, not NaN
    const JsonValue* claims = json_member(v, "claims");
    REQUIRE(claims->items.size() == 4);
    for (const JsonValue& c : claims->items) CHECK(json_member(c, "verdict")->text == "inconclusive");
    CHECK(json_member(claims->items[0], "qualifier")->text == "agents medium, large not run");
    const JsonValue* warnings = json_member(v, "warnings");
    bool torn = false, no_json = false;
    for (const JsonValue& w : warnings->items) {
      torn = torn || contains(w.text, "small-seed2.csv line 122");
      no_json = no_json || contains(w.text, "small-seed2: no usable run.json");
    }
    CHECK(torn);
    CHECK(no_json);
  }

  SUBCASE("the deployed networks' cost per action: table and plane") {
    // nas seed 1 names its network, seed 2's run.json does not; the fixed
    // 2x32's follows from the agent (3*32 + 32*32 + 32*3 = 1216), but
    // neither small run has a greedy mean, so only nas is on the plane.
    const std::string md = read_text(dir / "summary.md");
    CHECK(contains(md, "| NAS-DQN | 1 of 2 | 8576 | n/a | 3x64-tanh (1) |"));
    CHECK(contains(md, "| Fixed small (2x32) | 2 of 2 | 1216 | 11993 | 2x32-relu (2) |"));
    CHECK(contains(md, "Left out, no run with a known deployed network and a greedy mean: Fixed small (2x32)."));
    const std::string svg = read_text(dir / "figures" / "cost_plane.svg");
    CHECK(contains(svg, ">greedy mean return of the deployed policy<"));
    CHECK(contains(svg, "r=\"6\" fill=\"#D55E00\""));  // NAS-DQN's marker
    CHECK(contains(svg, "left out, deployed network unknown: Fixed small (2x32)"));
    JsonValue v;
    std::string why;
    REQUIRE_MESSAGE(parse_json(read_text(dir / "summary.json"), &v, &why), why);
    const JsonValue& run0 = json_member(v, "runs")->items[0];
    CHECK(json_member(run0, "deployed_arch")->text == "3x64-tanh");
    CHECK(json_member(run0, "deployed_macs")->number == 8576.0);
    CHECK(json_member(json_member(v, "runs")->items[1], "deployed_arch")->kind == JsonKind::kNull);
    CHECK(json_member(json_member(v, "runs")->items[2], "deployed_arch")->text == "2x32-relu");
  }

  SUBCASE("every SVG is well-formed, readable and inlined in report.html") {
    const std::string html = read_text(dir / "report.html");
    for (const std::string& f : expected_figures) {
      const std::string svg = read_text(dir / "figures" / f);
      check_svg(svg, f);
      CHECK(contains(svg, "font-size=\"12\""));
      CHECK_FALSE(contains(svg, "font-size=\"1\""));
      INFO(f);
      CHECK(contains(html, svg));
    }
  }

  SUBCASE("report.html is a well-formed self-contained page with the claims and parameters") {
    const std::string html = read_text(dir / "report.html");
    const XmlResult x = check_markup(html, true);
    INFO(x.error);
    CHECK(x.ok);
    CHECK(x.root == "html");
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK_FALSE(contains(html, "http://www.w3.org/2000/svg\" href"));
    CHECK_FALSE(contains(html, "<script"));
    CHECK_FALSE(contains(html, "src=\""));
    for (const char* id : {"(a) NAS-DQN beats the fixed baselines", "(b) NAS-DQN converges about 3",
                           "(c) NAS-DQN has lower variance", "(d) NAS-DQN&#39;s compute overhead"}) {
      INFO(id);
      CHECK(contains(html, id));
    }
    CHECK(contains(html, "inconclusive (agents medium, large not run)"));
    CHECK(contains(html, "dqn.gamma"));
    CHECK(contains(html, "&lt;b&gt;&amp;amp"));  // config text escaped
    CHECK_FALSE(contains(html, "<b>&amp"));
    const std::string md = read_text(dir / "summary.md");
    CHECK(contains(md, "SAMPLE standard deviation"));
    CHECK(contains(md, "(a) NAS-DQN beats the fixed baselines"));
    CHECK(contains(md, "0 of 2 reached"));
  }

  SUBCASE("the same runs give the same bytes") {
    const std::string first = read_text(dir / "report.html");
    const std::string json = read_text(dir / "summary.json");
    REQUIRE(build_report(dir.string(), &error));
    CHECK(read_text(dir / "report.html") == first);
    CHECK(read_text(dir / "summary.json") == json);
  }
}

TEST_CASE("build_report without runs fails with a clear message") {
  const fs::path dir = fresh_dir("report_empty");
  std::string error;
  CHECK_FALSE(build_report(dir.string(), &error));
  CHECK(contains(error, "no runs"));
  CHECK_FALSE(fs::exists(dir / "report.html"));

  error.clear();
  CHECK_FALSE(build_report((dir / "does-not-exist").string(), &error));
  CHECK(contains(error, "cannot list"));
}

TEST_CASE("odd agent names are escaped everywhere and runs with one file still count") {
  const fs::path dir = fresh_dir("report_odd");
  std::vector<Episode> eps;
  for (int e = 1; e <= 30; ++e) eps.push_back({static_cast<double>(e), 2, 32, "relu"});
  write_episodes(dir, "a<b&\"c'", 1, eps);
  write_run_json(dir, "nas", 3, 5.0, 0.1);  // run.json only, no episodes
  std::string error;
  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);
  for (const auto& entry : fs::directory_iterator(dir / "figures")) check_svg(read_text(entry.path()), entry.path().string());
  const std::string html = read_text(dir / "report.html");
  const XmlResult x = check_markup(html, true);
  INFO(x.error);
  CHECK(x.ok);
  CHECK(contains(html, "a&lt;b&amp;&quot;c&#39;"));
  JsonValue v;
  REQUIRE(parse_json(read_text(dir / "summary.json"), &v, &error));
  CHECK(json_member(v, "agents")->items.size() == 2);
  const std::string csv = read_text(dir / "summary.csv");
  CHECK(contains(csv, "nas,3,,,,,5,0.1,"));
  CHECK(contains(csv, "\"a<b&\"\"c'\",1,"));
}
