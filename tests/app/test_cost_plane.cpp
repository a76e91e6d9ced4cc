// The return-against-cost-per-action plane (cost_plane.h) and its table on
// hand-made contents (no runs, no DP): each agent's mean multiply-
// accumulates and shapes with their counts, the points and markers in % of
// the optimum, the agents left out and named, the log axis, and the same
// in the study report (study.md, study.csv, study.html), with the pairs of
// the new agents.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "report/cost_plane.h"
#include "report/m4_act_cost.h"
#include "report/deployed_network.h"
#include "report/study_contents.h"
#include "report/study_report.h"
#include "run/agents.h"
#include "svg/svg_scatter.h"

using namespace nasdqn_app;
using nasdqn_app_test::slurp;

namespace {

RunMetrics run(const std::string& agent, unsigned seed, double greedy, const std::string& arch) {
  RunMetrics m;
  m.agent = agent;
  m.seed = seed;
  m.episodes = 300;
  m.final_mean = greedy - 10.0;
  m.greedy_mean = greedy;
  m.deployed_arch = arch;
  // As the run reader and summary_parse complete it: the fixed agents'
  // shapes from their names, every known shape's cost from the shape.
  complete_deployed_network(agent, &m.deployed_arch, &m.deployed_macs);
  return m;
}

// grow deploys 2x32 once and 3x64 twice; nas names no network (runs from
// before run.json did); small and medium are the fixed references. Greedy
// means on a pendulum whose optimum is 200.
ReportContents contents() {
  std::vector<RunMetrics> runs = {
      run("nas", 1, 150.0, ""),          run("nas", 2, 170.0, ""),          run("nas", 3, 160.0, ""),
      run("small", 1, 180.0, ""),        run("small", 2, 184.0, ""),        run("small", 3, 188.0, ""),
      run("medium", 1, 196.0, ""),       run("medium", 2, 198.0, ""),       run("medium", 3, 194.0, ""),
      run("grow", 1, 182.0, "2x32-relu"), run("grow", 2, 196.0, "3x64-relu"), run("grow", 3, 198.0, "3x64-relu"),
  };
  ReportOptions options;
  options.bootstrap.resamples = 400;
  return report_from_metrics(runs, {}, options);
}

Yardstick optimum_200() {
  Yardstick y;
  y.optimal = 200.0;
  y.zero_torque = 100.0;
  y.random_action = 80.0;
  y.known = true;
  return y;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const CostPlaneAgent* find(const CostPlane& plane, const std::string& agent) {
  for (const CostPlaneAgent& a : plane.agents) {
    if (a.agent == agent) return &a;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("deployed network: a fixed agent's shape is the one the run loop trains; names parse back") {
  for (const char* agent : {"small", "medium", "large", "nas", "grow", "race"}) {
    CAPTURE(agent);
    nasdqn::TrainerConfig c;
    const bool fixed = apply_agent(agent, &c) && c.agent == nasdqn::AgentKind::kFixed;
    CHECK(fixed_agent_arch(agent) == (fixed ? arch_label(c.fixed_arch) : std::string()));
  }
  CHECK(fixed_agent_arch("medium") == "3x64-relu");
  nasdqn::ArchConfig a;
  REQUIRE(parse_arch_text("4x128-lrelu", &a));
  CHECK(a == nasdqn::ArchConfig{4, 128, nasdqn::Activation::kLeakyRelu});
  REQUIRE(parse_arch_text("1x8-leaky_relu", &a));
  CHECK(a.units == 8);
  for (const char* bad : {"", "3x64", "x64-relu", "3x-relu", "9x64-relu", "3x2000-relu", "3x64-swish", "03x64-relu",
                          "3x64-relu "}) {
    CAPTURE(bad);
    CHECK_FALSE(parse_arch_text(bad, &a));
  }
  std::string arch;
  double macs = std::nan("");
  complete_deployed_network("large", &arch, &macs);
  CHECK(arch == "4x128-relu");
  CHECK(macs == 49920.0);  // 3*128 + 3*128*128 + 128*3
  arch = "2x64-relu";       // named by run.json: kept, its cost from the shape
  macs = std::nan("");
  complete_deployed_network("grow", &arch, &macs);
  CHECK(macs == 3.0 * 64 + 64.0 * 64 + 64.0 * 3);
  arch.clear();
  macs = std::nan("");
  complete_deployed_network("nas", &arch, &macs);
  CHECK(arch.empty());
  CHECK(std::isnan(macs));
}

TEST_CASE("cost table: runs with a known network, mean MACs per action, shapes with their counts") {
  const ReportContents r = contents();
  const std::vector<std::vector<std::string>> rows = cost_table_rows(r);
  REQUIRE(rows.size() == 4);
  // Report order: nas, small, medium, grow.
  CHECK(rows[0] == std::vector<std::string>{"NAS-DQN", "0 of 3", "n/a", "n/a", "not recorded"});
  CHECK(rows[1] == std::vector<std::string>{"Fixed small (2x32)", "3 of 3", "1216", "11993", "2x32-relu (3)"});
  CHECK(rows[2] == std::vector<std::string>{"Fixed medium (3x64)", "3 of 3", "8576", "69762", "3x64-relu (3)"});
  // (1216 + 8576 + 8576) / 3 = 6122.67 MACs; (11,993 + 2 x 69,762) / 3 =
  // 50,505.7 M4F instructions; the shape with more runs first.
  CHECK(rows[3] ==
        std::vector<std::string>{"Grow on plateau", "3 of 3", "6123", "50506", "3x64-relu (2), 2x32-relu (1)"});
  CHECK(cost_table_header().size() == rows[0].size());
}

TEST_CASE("the M4F instruction table is the one platform/cortex-m/README.md gives for tools/act-cost") {
  const std::string all = slurp(std::string(NASDQN_SOURCE_DIR) + "/platform/cortex-m/README.md");
  const std::size_t table = all.find("| M4F instructions, -Os | M4F instructions, -O3 |");
  REQUIRE(table != std::string::npos);
  const std::string readme = all.substr(table);
  int checked = 0;
  for (const char* layers : {"2", "3", "4"}) {
    for (const char* units : {"32", "64", "128"}) {
      const std::string shape = std::string(layers) + "x" + units;
      M4ActCost cost;
      REQUIRE(m4_act_cost_of(shape + "-relu", &cost));
      const std::size_t row = readme.find("\n| " + shape + " | ");
      REQUIRE(row != std::string::npos);
      const std::string line = readme.substr(row + 1, readme.find('\n', row + 1) - row - 1);
      auto with_commas = [](double v) {
        std::string digits = std::to_string(static_cast<long long>(v)), out;
        for (std::size_t k = 0; k < digits.size(); ++k) {
          if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
          out += digits[k];
        }
        return out;
      };
      CAPTURE(line);
      CHECK(line.find("| " + with_commas(cost.instructions_os) + " | " + with_commas(cost.instructions_o3) + " |") !=
            std::string::npos);
      ++checked;
    }
  }
  CHECK(checked == 9);
  M4ActCost none;
  CHECK_FALSE(m4_act_cost_of("2x32-tanh", &none));
}

TEST_CASE("cost plane: a point per run in % of optimal, a marker per agent, unknown shapes left out and named") {
  const ReportContents r = contents();
  const CostPlane plane = cost_plane_of(r, optimum_200());
  CHECK(plane.percent);
  REQUIRE(plane.agents.size() == 3);
  REQUIRE(plane.left_out.size() == 1);
  CHECK(plane.left_out[0] == "NAS-DQN");
  const CostPlaneAgent* grow = find(plane, "grow");
  REQUIRE(grow != nullptr);
  CHECK(grow->macs == std::vector<double>{1216.0, 8576.0, 8576.0});
  CHECK(grow->score == std::vector<double>{91.0, 98.0, 99.0});
  CHECK(grow->mean_macs == doctest::Approx(6122.6667).epsilon(1e-6));
  CHECK(grow->score_summary.mean == doctest::Approx(96.0));
  // Every grow run is on the plane, so its interval is the headline's
  // greedy-mean interval, in % of the optimum.
  const AgentSummary* headline = find_agent(r.agents, "grow");
  REQUIRE(headline != nullptr);
  CHECK(grow->score_summary.ci_lo == doctest::Approx(headline->greedy_mean.ci_lo / 2.0));
  CHECK(grow->score_summary.ci_hi == doctest::Approx(headline->greedy_mean.ci_hi / 2.0));
  CHECK(grow->score_summary.ci_lo <= 96.0);
  CHECK(grow->score_summary.ci_hi >= 96.0);
  // Without a yardstick (the run report): the return itself.
  const CostPlane raw = cost_plane_of(r, Yardstick{});
  CHECK_FALSE(raw.percent);
  CHECK(find(raw, "small")->score == std::vector<double>{180.0, 184.0, 188.0});

  const std::string caption = cost_plane_caption(plane);
  CHECK(contains(caption, "as % of the scenario's optimal mean return"));
  CHECK(contains(caption, "Left out, no run with a known deployed network and a greedy mean: NAS-DQN."));

  const std::string svg = cost_plane_svg(plane, "Return against cost per action: swingup");
  CHECK(contains(svg, "left out, deployed network unknown: NAS-DQN"));
  CHECK(contains(svg, ">cost per action: multiply-accumulates of one forward pass (log scale)<"));
  CHECK(contains(svg, ">greedy mean of the deployed policy, % of optimal<"));
  CHECK(contains(svg, ">optimal (100%)<"));
  // The axis spans the decades around 1216..8576: 1000 to 10000.
  CHECK(contains(svg, ">1000<"));
  CHECK(contains(svg, ">10000<"));
  CHECK_FALSE(contains(svg, ">100000<"));
  // Grow's three runs light, its marker large with an outline.
  const std::string grow_point = "r=\"3\" fill=\"#999933\" fill-opacity=\"0.35\"";
  std::size_t light = 0;
  for (std::size_t at = 0; (at = svg.find(grow_point, at)) != std::string::npos; ++at) ++light;
  CHECK(light == 3);
  CHECK(contains(svg, "r=\"6\" fill=\"#999933\" stroke=\"#222222\""));
  CHECK_FALSE(contains(svg, "fill=\"#D55E00\""));  // NAS-DQN's colour: not on the plane
}

TEST_CASE("log ticks: whole decades around the data, ticks at 1, 2 and 5") {
  const LogTicks t = log_ticks(1216.0, 49920.0);
  CHECK(t.lo == 1000.0);
  CHECK(t.hi == 100000.0);
  CHECK(t.values == std::vector<double>{1000.0, 2000.0, 5000.0, 10000.0, 20000.0, 50000.0, 100000.0});
  const LogTicks exact = log_ticks(1000.0, 1000.0);  // one value on a power of ten: one decade above it
  CHECK(exact.lo == 1000.0);
  CHECK(exact.hi == 10000.0);
  const LogTicks none = log_ticks(-1.0, 0.0);
  CHECK(none.lo == 1.0);
  CHECK(none.hi == 10.0);
}

TEST_CASE("study report: the cost table and figure per scenario, the cost in study.csv, the new agents' pairs") {
  StudyContents study;
  study.scenarios.push_back(scenario_result_of("swingup", contents(), optimum_200()));
  const ScenarioResult& s = study.scenarios[0];
  // grow vs small and grow vs medium (no large here); race vs random-race
  // only where both ran.
  std::vector<std::string> pairs;
  for (const PairComparison& p : s.pairs) pairs.push_back(p.a + " vs " + p.b);
  CHECK(pairs == std::vector<std::string>{"nas vs medium", "grow vs small", "grow vs medium"});
  const PairComparison& grow_small = s.pairs[1];
  // grow's finals 172, 186, 188 against small's 170, 174, 178: 7 of 9 pairs.
  CHECK(grow_small.p == doctest::Approx(7.0 / 9.0));

  const std::string md = study_markdown(study);
  CHECK(contains(md, "| Grow on plateau | 3 of 3 | 6123 | 50506 | 3x64-relu (2), 2x32-relu (1) |"));
  CHECK(contains(md, "| NAS-DQN | 0 of 3 | n/a | n/a | not recorded |"));
  CHECK(contains(md, "Figure: `figures/cost_plane_swingup.svg`."));
  CHECK(contains(md, "| grow | small | 0.78 ["));
  const std::string csv = study_csv(study);
  CHECK(contains(csv, ",deployed_runs,deployed_macs_mean\n"));
  CHECK(contains(csv, ",3,6122.66667\n"));  // grow, %.9g
  CHECK(contains(csv, ",0,\n"));           // nas: no known network
  const std::string html = study_html(study, {performance_profile_svg(s)});
  CHECK(contains(html, cost_plane_svg(s)));
  CHECK(contains(html, "<h3>Cost per action of the deployed policy</h3>"));

  std::vector<RunMetrics> racing = {run("race", 1, 190.0, "3x64-relu"), run("random-race", 1, 185.0, "2x32-relu")};
  ReportOptions options;
  options.bootstrap.resamples = 100;
  const ScenarioResult race = scenario_result_of("balance", report_from_metrics(racing, {}, options), optimum_200());
  REQUIRE(race.pairs.size() == 1);
  CHECK(race.pairs[0].a == "race");
  CHECK(race.pairs[0].b == "random-race");
  CHECK(race.pairs[0].p == 1.0);
}

TEST_CASE("cost plane: the Pareto set of a race's final candidates, a point per shape, no marker") {
  std::vector<RunMetrics> runs = {run("medium", 1, 196.0, ""), run("race", 1, 190.0, "3x64-relu"),
                                  run("race", 2, 194.0, "2x64-relu")};
  // Seed 1 ended with 2x32 (150) and 3x64 (190); seed 2 with 2x32 (170),
  // 2x64 (194) and 4x128 (192). 2x32 averages 160; 3x64 and 4x128 are
  // dearer than 2x64 and worse, so the set is 2x32 and 2x64.
  runs[1].kept.random_return = 90.0;
  runs[1].kept.networks = {{"2x32-relu", 1216, 150.0, 150.0}, {"3x64-relu", 8576, 191.0, 190.0}};
  runs[2].kept.random_return = 90.0;
  runs[2].kept.networks = {
      {"2x32-relu", 1216, 171.0, 170.0}, {"2x64-relu", 4480, 195.0, 194.0}, {"4x128-relu", 49920, 193.0, 192.0}};
  ReportOptions options;
  options.bootstrap.resamples = 200;
  const ReportContents r = report_from_metrics(runs, {}, options);
  const CostPlane plane = cost_plane_of(r, optimum_200());
  REQUIRE(plane.pareto.size() == 1);
  const CostPlaneAgent& p = plane.pareto[0];
  CHECK(p.agent == "race");
  REQUIRE(p.macs.size() == 2);
  CHECK(p.macs[0] == 1216.0);
  CHECK(p.score[0] == doctest::Approx(80.0));  // 160 of 200
  CHECK(p.macs[1] == 4480.0);
  CHECK(p.score[1] == doctest::Approx(97.0));
  const std::string svg = cost_plane_svg(plane, "t");
  CHECK(svg.find("Pareto set of the final candidates") != std::string::npos);
  CHECK(cost_plane_caption(plane).find("Pareto set") != std::string::npos);
  // The medium network kept nothing: no set for it.
  CHECK(cost_plane_of(contents(), optimum_200()).pareto.empty());
}
