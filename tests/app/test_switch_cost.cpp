// The cost of an architecture switch (switch_cost.h) on hand-built return
// series, its per-agent summary, and the "Cost of a switch" parts of the
// report over a small run directory.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "text_files.h"
#include "report/json_mini.h"
#include "report/report.h"
#include "report/report_agents.h"
#include "report/report_summaries.h"
#include "report/run_reader.h"
#include "common/stats.h"
#include "report/switch_cost.h"

using namespace nasdqn_app;
namespace fs = std::filesystem;

namespace {

// Episodes first..last (1-based, inclusive) set to `value`.
void fill(std::vector<double>* returns, std::size_t first, std::size_t last, double value) {
  if (returns->size() < last) returns->resize(last, 0.0);
  for (std::size_t e = first; e <= last; ++e) (*returns)[e - 1] = value;
}

DecisionRow decision(unsigned episode, bool switched) {
  DecisionRow d;
  d.episode = episode;
  d.switched = switched;
  d.previous = "2x32-relu";
  d.chosen = switched ? "3x64-tanh" : "2x32-relu";
  return d;
}

// 100 episodes at 100 except 51..55 at 0, one switch after episode 50:
//   before = 100; after = (5*0 + 15*100)/20 = 75;
//   recovery: for k < 25 the window of the last min(k, 20) episodes still
//   holds some of the zeros; k = 24 covers 5..24 after the switch (one zero,
//   mean 95 = 100 - 5% exactly, which counts), k = 23 two zeros (90).
std::vector<double> dip_series() {
  std::vector<double> r;
  fill(&r, 1, 100, 100.0);
  fill(&r, 51, 55, 0.0);
  return r;
}

using nasdqn_app_test::read_text;
using nasdqn_app_test::write_text;

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(NASDQN_TEST_TMP) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  return dir;
}

// Only the columns the reader needs, so the fixture does not depend on the
// full formats of run_files.h.
// Episodes after `switch_after` (0: none) ran decision(e, true)'s chosen
// 3x64-tanh, as the reader checks against the decisions file.
void write_episodes(const fs::path& dir, const std::string& stem, const std::vector<double>& returns,
                    std::size_t switch_after = 0) {
  std::string text = "episode,return,layers,units,activation\n";
  char line[96];
  for (std::size_t i = 0; i < returns.size(); ++i) {
    const bool switched = switch_after > 0 && i + 1 > switch_after;
    std::snprintf(line, sizeof line, "%zu,%.9g,%s\n", i + 1, returns[i], switched ? "3,64,tanh" : "2,32,relu");
    text += line;
  }
  write_text(dir / "runs" / (stem + ".csv"), text);
}

// Columns the reader does not know (transfer, drift_after) sit between the
// ones it reads: it must find its columns by name and ignore the others.
void write_decisions(const fs::path& dir, const std::string& stem, const std::vector<DecisionRow>& rows) {
  std::string text = "update,episode,previous,transfer,chosen,switched,drift_after\n";
  unsigned update = 1;
  for (const DecisionRow& d : rows) {
    text += std::to_string(update++) + "," + std::to_string(d.episode) + "," + d.previous + ",preserve+distill," +
            d.chosen + "," + (d.switched ? "1" : "0") + ",0.125\n";
  }
  write_text(dir / "runs" / (stem + "-decisions.csv"), text);
}

}  // namespace

TEST_CASE("switch cost: before, after, dip, ratio and recovery of one switch") {
  const RunSwitchCost c = run_switch_cost(dip_series(), {decision(50, true)});
  REQUIRE(c.switches.size() == 1);
  const SwitchCost& s = c.switches[0];
  CHECK(s.episode == 50);
  CHECK(s.before == 100.0);
  CHECK(s.after == 75.0);
  CHECK(s.dip == -25.0);
  CHECK(s.ratio == 0.75);
  REQUIRE(s.recovery.has_value());
  CHECK(*s.recovery == 24);
  CHECK(c.excluded == 0);
  CHECK(c.mean_dip == -25.0);
  CHECK(c.ratio == 0.75);
  CHECK(c.median_recovery == 24.0);
  CHECK(c.never_recovered == 0);
}

TEST_CASE("switch cost: a switch that does no harm recovers after one episode; rows that did not switch cost nothing") {
  std::vector<double> r;
  fill(&r, 1, 60, 50.0);
  fill(&r, 61, 80, 60.0);
  const RunSwitchCost c = run_switch_cost(r, {decision(20, false), decision(40, true), decision(60, false)});
  REQUIRE(c.switches.size() == 1);
  CHECK(c.switches[0].episode == 40);
  CHECK(c.switches[0].dip == 0.0);
  CHECK(c.switches[0].ratio == 1.0);
  CHECK(c.switches[0].recovery == std::optional<std::size_t>(1));
}

TEST_CASE("switch cost: the recovery search stops at the next architecture update") {
  // Recovery needs k = 24; the next update (switched or not) bounds k by its
  // distance, inclusive: the episode it follows still ran the new network.
  const std::vector<double> r = dip_series();
  CHECK(run_switch_cost(r, {decision(50, true), decision(74, false)}).switches[0].recovery ==
        std::optional<std::size_t>(24));
  const RunSwitchCost cut = run_switch_cost(r, {decision(50, true), decision(73, false)});
  CHECK_FALSE(cut.switches[0].recovery.has_value());
  CHECK(cut.never_recovered == 1);
  CHECK(std::isnan(cut.median_recovery));
  // The decisions need not be in episode order for the cut to be found.
  CHECK_FALSE(run_switch_cost(r, {decision(90, false), decision(70, false), decision(50, true)})
                  .switches[0]
                  .recovery.has_value());

  // Never reached before the end of the run.
  std::vector<double> low;
  fill(&low, 1, 30, 100.0);
  fill(&low, 31, 60, 90.0);
  const RunSwitchCost never = run_switch_cost(low, {decision(30, true)});
  REQUIRE(never.switches.size() == 1);
  CHECK(never.switches[0].dip == -10.0);
  CHECK_FALSE(never.switches[0].recovery.has_value());
  CHECK(never.never_recovered == 1);
}

TEST_CASE("switch cost: only switches with a full window on both sides are counted") {
  std::vector<double> r;
  fill(&r, 1, 100, 10.0);
  // 19: one episode short before; 20: exactly a full window; 80: exactly 20
  // after; 81: one short; 100: the update after the final episode.
  const RunSwitchCost c = run_switch_cost(
      r, {decision(19, true), decision(20, true), decision(80, true), decision(81, true), decision(100, true)});
  REQUIRE(c.switches.size() == 2);
  CHECK(c.switches[0].episode == 20);
  CHECK(c.switches[1].episode == 80);
  CHECK(c.excluded == 3);

  const RunSwitchCost none = run_switch_cost(r, {decision(100, true)});
  CHECK(none.switches.empty());
  CHECK(none.excluded == 1);
  CHECK(std::isnan(none.mean_dip));
  CHECK(std::isnan(none.ratio));
  CHECK(std::isnan(none.median_recovery));
  CHECK(run_switch_cost({}, {decision(5, true)}).switches.empty());
}

TEST_CASE("switch cost: the run's ratio is mean(after) / mean(before), the median over recovered switches") {
  // Switch at 20: before 100, after 50, never back to 95 before the update
  // at 60. Switch at 60: before 50 (41..60), after 40 (61..80), back to
  // 47.5 at k = 21 (episodes 62..81: 19*40 + 200 = 960, mean 48; k = 20 is
  // 61..80, all 40). Switch at 105: before 50, after 50, back at once.
  std::vector<double> r;
  fill(&r, 1, 20, 100.0);
  fill(&r, 21, 60, 50.0);
  fill(&r, 61, 80, 40.0);
  fill(&r, 81, 81, 200.0);
  fill(&r, 82, 125, 50.0);
  const RunSwitchCost c = run_switch_cost(r, {decision(20, true), decision(60, true), decision(105, true)});
  REQUIRE(c.switches.size() == 3);
  CHECK(c.switches[0].dip == -50.0);
  CHECK_FALSE(c.switches[0].recovery.has_value());
  CHECK(c.switches[1].before == 50.0);
  CHECK(c.switches[1].after == 40.0);
  CHECK(c.switches[1].recovery == std::optional<std::size_t>(21));
  CHECK(c.switches[2].dip == 0.0);
  CHECK(c.switches[2].recovery == std::optional<std::size_t>(1));
  // (50 + 40 + 50) / (100 + 50 + 50), not the mean of the per-switch
  // ratios (0.5 + 0.8 + 1) / 3.
  CHECK(c.ratio == doctest::Approx(0.7));
  CHECK(c.ratio != doctest::Approx(2.3 / 3.0));
  CHECK(c.mean_dip == doctest::Approx(-20.0));
  CHECK(c.median_recovery == 11.0);  // of {1, 21}: the two middle values averaged
  CHECK(c.never_recovered == 1);
}

TEST_CASE("switch cost: no ratio from a non-positive before; window and tolerance are parameters") {
  std::vector<double> r;
  fill(&r, 1, 20, -100.0);
  fill(&r, 21, 40, -120.0);
  const RunSwitchCost neg = run_switch_cost(r, {decision(20, true)});
  REQUIRE(neg.switches.size() == 1);
  CHECK(neg.switches[0].dip == -20.0);
  CHECK(std::isnan(neg.switches[0].ratio));
  CHECK(std::isnan(neg.ratio));
  // -120 < -100 - 5% of 100 = -105: never; with 25% tolerance (-125) at once.
  CHECK_FALSE(neg.switches[0].recovery.has_value());
  SwitchCostConfig loose;
  loose.tolerance = 0.25;
  CHECK(run_switch_cost(r, {decision(20, true)}, loose).switches[0].recovery == std::optional<std::size_t>(1));

  // Window 5: the switch after episode 10 of a 15-episode run is counted
  // (it has only 5 episodes after it), the default window excludes it.
  std::vector<double> s;
  fill(&s, 1, 10, 10.0);
  fill(&s, 11, 15, 4.0);
  SwitchCostConfig w5;
  w5.window = 5;
  const RunSwitchCost c5 = run_switch_cost(s, {decision(10, true)}, w5);
  REQUIRE(c5.switches.size() == 1);
  CHECK(c5.switches[0].after == 4.0);
  CHECK(c5.switches[0].ratio == 0.4);
  CHECK(run_switch_cost(s, {decision(10, true)}).switches.empty());
  CHECK(kSwitchWindow == 20);
  CHECK(kSwitchTolerance == 0.05);
}

TEST_CASE("switch cost per agent: summarised across runs, each metric with its own bootstrap seed") {
  std::vector<RunData> runs(4);
  for (unsigned k = 0; k < 3; ++k) {
    runs[k].agent = "nas";
    runs[k].seed = k + 1;
    runs[k].has_episodes = runs[k].has_decisions = true;
  }
  runs[0].returns = dip_series();  // one switch, dip -25
  runs[0].decisions = {decision(50, true)};
  fill(&runs[1].returns, 1, 40, 100.0);  // two switches, dips -20 and 0
  fill(&runs[1].returns, 41, 80, 80.0);
  runs[1].decisions = {decision(40, true), decision(60, true)};
  fill(&runs[2].returns, 1, 100, 100.0);  // decisions, but no switch
  runs[2].decisions = {decision(50, false)};
  runs[3].agent = "small";  // no decisions file
  runs[3].seed = 1;
  runs[3].has_episodes = true;
  fill(&runs[3].returns, 1, 100, 100.0);

  RunData no_episodes;  // a decisions file alone: unknown, not "no switch"
  no_episodes.agent = "nas";
  no_episodes.seed = 4;
  no_episodes.has_decisions = true;
  no_episodes.decisions = {decision(50, true)};
  runs.push_back(no_episodes);

  std::vector<RunMetrics> metrics;
  for (const RunData& run : runs) metrics.push_back(compute_run_metrics(run, MetricsConfig{}));
  CHECK_FALSE(metrics.back().has_switch_cost);
  CHECK_FALSE(metrics[3].has_switch_cost);
  CHECK(metrics[0].has_switch_cost);
  const BootstrapConfig bootstrap;
  const std::vector<AgentSummary> agents = summarise_agents(metrics, bootstrap);
  const AgentSummary* nas = find_agent(agents, "nas");
  const AgentSummary* small = find_agent(agents, "small");
  REQUIRE(nas != nullptr);
  REQUIRE(small != nullptr);

  CHECK(nas->switches_counted.values == std::vector<double>{1.0, 2.0, 0.0});
  CHECK(nas->switch_dip.values == std::vector<double>{-25.0, -10.0});  // the run without a switch has no value
  CHECK(nas->switch_dip.mean == -17.5);
  CHECK(nas->switch_ratio.values == std::vector<double>{0.75, 80.0 * 2 / (100.0 + 80.0)});
  CHECK(nas->switch_never_recovered.values == std::vector<double>{0.0, 1.0});  // -20 never gets back to 95
  CHECK(nas->switch_recovery.values == std::vector<double>{24.0, 1.0});
  CHECK(nas->switch_dips == std::vector<double>{-25.0, -20.0, 0.0});
  CHECK(nas->switch_dip.ci_lo >= -25.0);
  CHECK(nas->switch_dip.ci_hi <= -10.0);
  BootstrapConfig own = bootstrap;
  own.seed = bootstrap.seed ^ label_hash("nas/switch_dip");
  const Interval expected = bootstrap_mean_ci(nas->switch_dip.values, own);
  CHECK(nas->switch_dip.ci_lo == expected.lo);
  CHECK(nas->switch_dip.ci_hi == expected.hi);

  CHECK(small->switches_counted.n == 0);
  CHECK(small->switch_dip.n == 0);
  CHECK(small->switch_dips.empty());
}

TEST_CASE("the preserve+distill agents: labels, report order, the paper's colours kept") {
  CHECK(agent_label("nas-fp") == "NAS-DQN (preserve+distill)");
  CHECK(agent_label("random-fp") == "Random-NAS (preserve+distill)");
  CHECK(ordered_agents({"large", "random-fp", "small", "nas-fp", "random", "nas", "medium", "zeta"}) ==
        std::vector<std::string>{"nas", "nas-fp", "random", "random-fp", "small", "medium", "large", "zeta"});
  const std::vector<std::string> all = {"nas", "nas-fp", "random", "random-fp", "small", "medium", "large", "zeta"};
  const char* const paper[][2] = {{"nas", "#D55E00"}, {"random", "#0072B2"}, {"small", "#009E73"},
                                  {"medium", "#CC79A7"}, {"large", "#E69F00"}};
  for (const auto& p : paper) CHECK(agent_colour(p[0], all) == p[1]);
  std::vector<std::string> colours;
  for (const std::string& a : all) colours.push_back(agent_colour(a, all));
  for (std::size_t i = 0; i < colours.size(); ++i) {
    for (std::size_t j = i + 1; j < colours.size(); ++j) CHECK(colours[i] != colours[j]);
  }
  CHECK(agent_changes_architecture("nas-fp"));
  CHECK(agent_changes_architecture("random-fp"));
  CHECK_FALSE(agent_changes_architecture("medium"));
}

TEST_CASE("the report shows the cost of a switch in every output") {
  const fs::path dir = fresh_dir("switch_cost_report");
  write_episodes(dir, "nas-fp-seed1", dip_series(), 50);
  // The second switch goes back from the network the first one chose.
  DecisionRow back = decision(100, true);
  back.previous = "3x64-tanh";
  back.chosen = "2x32-relu";
  write_decisions(dir, "nas-fp-seed1", {decision(50, true), back});
  std::vector<double> flat;
  fill(&flat, 1, 100, 100.0);
  write_episodes(dir, "medium-seed1", flat);
  write_decisions(dir, "medium-seed1", {decision(50, false)});
  write_episodes(dir, "random-fp-seed1", flat);  // no decisions file
  std::string error;
  REQUIRE_MESSAGE(build_report(dir.string(), &error), error);

  const RunData read = read_run(dir.string(), "nas-fp", 1);
  REQUIRE(read.decisions.size() == 2);
  CHECK(read.decisions[0].episode == 50);
  CHECK(read.decisions[0].switched);
  CHECK(read.decisions[0].chosen == "3x64-tanh");
  CHECK(read.warnings.empty());

  const std::string md = read_text(dir / "summary.md");
  REQUIRE(contains(md, "### Cost of a switch"));
  CHECK(contains(md, "| agent | runs | switches counted | mean dip \u00b1 std |"));
  // One counted switch (the update after episode 100 has no after-window).
  CHECK(contains(md, "| NAS-DQN (preserve+distill) | 1 | 1 | -25 | n/a | 0.75 | n/a | 24 | 0 of 1 |"));
  CHECK(contains(md, "| Fixed medium (3x64) | 1 | 0 | n/a | n/a | n/a | n/a | n/a | n/a |"));
  CHECK(contains(md, "| Random-NAS (preserve+distill) | 0 | n/a |"));
  CHECK(contains(md, "random-fp-seed1: no decisions file"));
  CHECK(md.find("NAS-DQN (preserve+distill)") < md.find("Random-NAS (preserve+distill)"));

  const std::string html = read_text(dir / "report.html");
  CHECK(contains(html, "<h3 id=\"switch-cost\">Cost of a switch</h3>"));
  CHECK(contains(html, "<td>NAS-DQN (preserve+distill)</td><td>1</td><td>1</td><td>-25</td>"));
  CHECK(contains(html, "<figure id=\"switch_dip.svg\">"));
  CHECK(contains(html, "href=\"#switch_dip.svg\""));

  const std::string svg = read_text(dir / "figures" / "switch_dip.svg");
  CHECK(contains(html, svg));
  CHECK(contains(svg, "(1 switch)"));
  CHECK(contains(svg, "NAS-DQN"));
  CHECK_FALSE(contains(svg, "Fixed medium"));  // no switches: left out
  CHECK_FALSE(contains(svg, "Random-NAS"));
  CHECK(fs::exists(dir / "figures" / "architecture_over_time_nas-fp-seed1.svg"));

  // final_mean 95 (five zeros among 100 episodes), peak 100, no run.json.
  const std::string csv = read_text(dir / "summary.csv");
  CHECK(contains(csv, "\nnas-fp,1,95,"));
  CHECK(contains(csv, ",100,,,,,1,-25,0.75,24,0,\nrandom-fp,"));
  CHECK(contains(csv, "\nmedium,1,100,0,100,,,,,0,,,,,\n"));

  JsonValue v;
  REQUIRE_MESSAGE(parse_json(read_text(dir / "summary.json"), &v, &error), error);
  CHECK(json_member(*json_member(v, "parameters"), "switch_window")->number == 20.0);
  const JsonValue& run0 = json_member(v, "runs")->items[0];
  CHECK(json_member(run0, "agent")->text == "nas-fp");
  const JsonValue* sc = json_member(run0, "switch_cost");
  REQUIRE(sc != nullptr);
  CHECK(json_member(*sc, "counted")->number == 1.0);
  CHECK(json_member(*sc, "excluded")->number == 1.0);
  const JsonValue& sw = json_member(*sc, "switches")->items.at(0);
  CHECK(json_member(sw, "before")->number == 100.0);
  CHECK(json_member(sw, "after")->number == 75.0);
  CHECK(json_member(sw, "recovery")->number == 24.0);
  const JsonValue& agent0 = json_member(v, "agents")->items[0];
  CHECK(json_member(*json_member(*json_member(agent0, "metrics"), "switch_dip"), "mean")->number == -25.0);
  CHECK(json_member(agent0, "switch_dips")->items.size() == 1);
  const JsonValue* random_run = nullptr;
  for (const JsonValue& r : json_member(v, "runs")->items) {
    if (json_member(r, "agent")->text == "random-fp") random_run = &r;
  }
  REQUIRE(random_run != nullptr);
  CHECK(json_member(*random_run, "switch_cost")->kind == JsonKind::kNull);
}
