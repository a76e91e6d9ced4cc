// summary.json read back (summary_parse.h): a hand-written file with every
// kind of value the writer produces, then the errors; the deployed network
// and file flags written and read back, and older files without them. The round trip of
// written summaries is checked byte for byte by test_study (a study
// rebuilt from summaries) and by the run_dir fuzz target (every metric).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "report/deployed_network.h"
#include "report/report_json.h"
#include "report/summary_parse.h"

using namespace nasdqn_app;

namespace {

const char* const kParameters =
    "\"parameters\": {\"final_window\": 100, \"rolling_window\": 50, \"threshold\": 124.53, \"switch_window\": 20, "
    "\"switch_tolerance\": 0.05, \"bootstrap_resamples\": 10000, \"confidence\": 0.95}";

const char* const kNasRun =
    "{\"agent\": \"nas\", \"seed\": 3, \"episodes\": 60, \"final_mean\": 150.25, \"final_std\": 2.5, \"peak\": 199.5, "
    "\"episodes_to_threshold\": 41, \"train_seconds\": 1.5, \"switch_seconds\": null, \"updates\": 3, \"switches\": 1, "
    "\"greedy_mean\": 180.125, \"greedy_std\": null, \"files\": {\"episodes\": true, \"decisions\": true, "
    "\"run_json\": true}, \"switch_cost\": {\"counted\": 1, \"excluded\": 0, \"mean_dip\": -40, \"ratio\": 0.75, "
    "\"median_recovery\": 12, \"never_recovered\": 0, \"switches\": [{\"episode\": 20, \"before\": 160, \"after\": 120, "
    "\"dip\": -40, \"ratio\": 0.75, \"recovery\": 12}]}}";

const char* const kSmallRun =
    "{\"agent\": \"small\", \"seed\": 1, \"episodes\": 40, \"final_mean\": 90, \"final_std\": 1, \"peak\": 99, "
    "\"episodes_to_threshold\": null, \"train_seconds\": 0.5, \"switch_seconds\": 0, \"updates\": null, "
    "\"switches\": null, \"greedy_mean\": 95, \"greedy_std\": 0.5, \"files\": {}, \"switch_cost\": null}";

std::string summary(const std::string& runs) { return std::string("{") + kParameters + ", \"runs\": [" + runs + "]}"; }

}  // namespace

TEST_CASE("summary_parse: parameters, a run with a switch, a run without decisions") {
  SummaryRuns s;
  std::string error;
  REQUIRE_MESSAGE(parse_summary_runs(summary(std::string(kNasRun) + ", " + kSmallRun), &s, &error), error);
  CHECK(s.metrics.final_window == 100);
  CHECK(s.metrics.rolling_window == 50);
  CHECK(s.metrics.threshold == 124.53);
  CHECK(s.metrics.switch_cost.window == 20);
  CHECK(s.bootstrap.resamples == 10000);
  REQUIRE(s.runs.size() == 2);
  const RunMetrics& nas = s.runs[0];
  CHECK(nas.agent == "nas");
  CHECK(nas.seed == 3);
  CHECK(nas.final_count == 60);  // min(final window, episodes)
  CHECK(nas.final_mean == 150.25);
  CHECK(nas.episodes_to_threshold == std::optional<std::size_t>(41));
  CHECK(std::isnan(nas.switch_seconds));
  CHECK(std::isnan(nas.greedy_std));
  CHECK(nas.has_switch_cost);
  REQUIRE(nas.switch_cost.switches.size() == 1);
  CHECK(nas.switch_cost.switches[0].episode == 20);
  CHECK(nas.switch_cost.switches[0].dip == -40.0);
  CHECK(nas.switch_cost.switches[0].recovery == std::optional<std::size_t>(12));
  const RunMetrics& small = s.runs[1];
  CHECK_FALSE(small.episodes_to_threshold.has_value());
  CHECK(small.updates == 0);
  CHECK_FALSE(small.has_switch_cost);
}

TEST_CASE("summary_parse: what is not a summary.json says where") {
  SummaryRuns s;
  std::string error;
  CHECK_FALSE(parse_summary_runs("{\"parameters\": ", &s, &error));
  CHECK(error.find("line 1") != std::string::npos);
  CHECK_FALSE(parse_summary_runs("[]", &s, &error));
  CHECK(error == "not a JSON object");
  CHECK_FALSE(parse_summary_runs(std::string("{") + kParameters + "}", &s, &error));
  CHECK(error == "no \"runs\" array");
  std::string bad_seed = kSmallRun;
  bad_seed.replace(bad_seed.find("\"seed\": 1"), 9, "\"seed\": -1");
  CHECK_FALSE(parse_summary_runs(summary(bad_seed), &s, &error));
  CHECK(error == "runs[0]: \"seed\" is not a count");
  std::string no_mean = kSmallRun;
  no_mean.replace(no_mean.find("\"final_mean\""), 12, "\"final_mea\"");
  CHECK_FALSE(parse_summary_runs(summary(no_mean), &s, &error));
  CHECK(error == "runs[0]: \"final_mean\" is missing");
  std::string bad_switch = kNasRun;
  bad_switch.replace(bad_switch.find("{\"episode\": 20"), 14, "{\"episode\": \"x\"");
  CHECK_FALSE(parse_summary_runs(summary(bad_switch), &s, &error));
  CHECK(error == "runs[0] switch_cost switch: \"episode\" is not a count");
  // A bad second run: nothing half-read is kept.
  REQUIRE(parse_summary_runs(summary(kSmallRun), &s, &error));
  CHECK_FALSE(parse_summary_runs(summary(std::string(kSmallRun) + ", " + bad_switch), &s, &error));
  CHECK(error == "runs[1] switch_cost switch: \"episode\" is not a count");
  CHECK(s.runs.empty());
}

TEST_CASE("summary_parse: the deployed network, the files and the configuration; older files without them") {
  SummaryRuns s;
  std::string error;
  // kNasRun and kSmallRun are summaries written before the deployed network
  // was recorded: the fixed agent's follows from its name, the searching
  // agent's stays unknown rather than guessed; there is no "config".
  REQUIRE_MESSAGE(parse_summary_runs(summary(std::string(kNasRun) + ", " + kSmallRun), &s, &error), error);
  CHECK(s.runs[0].deployed_arch.empty());
  CHECK(std::isnan(s.runs[0].deployed_macs));
  CHECK(s.runs[1].deployed_arch == "2x32-relu");
  CHECK(s.runs[1].deployed_macs == 1216.0);  // 3*32 + 32*32 + 32*3
  CHECK(s.config.empty());
  CHECK(s.runs[0].files.decisions);
  CHECK_FALSE(s.runs[1].files.decisions);  // "files": {} says nothing was read

  // Written by this version: named per run, null for unknown.
  std::string named = kNasRun;
  named.replace(named.find("\"files\""), 7, "\"deployed_arch\": \"4x128-lrelu\", \"deployed_macs\": 49920, \"files\"");
  std::string unknown = kNasRun;
  unknown.replace(unknown.find("\"seed\": 3"), 9, "\"seed\": 4");
  unknown.replace(unknown.find("\"files\""), 7, "\"deployed_arch\": null, \"deployed_macs\": null, \"files\"");
  const std::string with_config = std::string("{") + kParameters +
                                  ", \"config\": {\"agents\": \"nas\", \"dqn.gamma\": \"0.99000001\", "
                                  "\"grow.interval\": \"50\"}, \"runs\": [" + named + ", " + unknown + "]}";
  REQUIRE_MESSAGE(parse_summary_runs(with_config, &s, &error), error);
  CHECK(s.runs[0].deployed_arch == "4x128-lrelu");
  CHECK(s.runs[0].deployed_macs == 49920.0);
  CHECK(s.runs[1].deployed_arch.empty());
  CHECK(std::isnan(s.runs[1].deployed_macs));
  REQUIRE(s.config.size() == 3);
  CHECK(s.config[1] == std::make_pair(std::string("dqn.gamma"), std::string("0.99000001")));
  CHECK(s.config[2].first == "grow.interval");

  std::string not_a_shape = named;
  not_a_shape.replace(not_a_shape.find("4x128-lrelu"), 11, "4x128-swish");
  CHECK_FALSE(parse_summary_runs(summary(not_a_shape), &s, &error));
  CHECK(error == "runs[0]: \"deployed_arch\" is not a network shape such as 3x64-relu");
  std::string fractional = named;
  fractional.replace(fractional.find("49920"), 5, "499.5");
  CHECK_FALSE(parse_summary_runs(summary(fractional), &s, &error));
  CHECK(error == "runs[0]: \"deployed_macs\" is not a count");
}

TEST_CASE("summary_parse: summary.json written from metrics reads back with every deployed network and file flag") {
  std::vector<RunMetrics> runs;
  const char* const shapes[] = {"2x32-relu", "3x64-relu", ""};
  for (unsigned k = 0; k < 3; ++k) {
    RunMetrics m;
    m.agent = "grow";
    m.seed = k + 1;
    m.episodes = 50;
    m.final_mean = 100.0 + k;
    m.greedy_mean = 150.0 + 0.125 * k;
    m.deployed_arch = shapes[k];
    m.deployed_macs = k == 0 ? 1216.0 : k == 1 ? 8576.0 : std::nan("");
    m.files = {true, k != 1, true};
    runs.push_back(m);
  }
  RunMetrics small;
  small.agent = "small";
  small.seed = 1;
  small.episodes = 50;
  complete_deployed_network(small.agent, &small.deployed_arch, &small.deployed_macs);
  runs.push_back(small);
  ReportOptions options;
  options.bootstrap.resamples = 200;
  const ReportContents written = report_from_metrics(runs, {{"agents", "grow,small"}}, options);
  SummaryRuns back;
  std::string error;
  REQUIRE_MESSAGE(parse_summary_runs(summary_json(written), &back, &error), error);
  REQUIRE(back.runs.size() == runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    CAPTURE(k);
    CHECK(back.runs[k].deployed_arch == runs[k].deployed_arch);
    CHECK((back.runs[k].deployed_macs == runs[k].deployed_macs ||
           (std::isnan(back.runs[k].deployed_macs) && std::isnan(runs[k].deployed_macs))));
    CHECK(back.runs[k].files.episodes == runs[k].files.episodes);
    CHECK(back.runs[k].files.decisions == runs[k].files.decisions);
    CHECK(back.runs[k].files.run_json == runs[k].files.run_json);
    CHECK(back.runs[k].greedy_mean == runs[k].greedy_mean);
  }
  CHECK(back.runs[3].deployed_arch == "2x32-relu");
  REQUIRE(back.config.size() == 1);
  CHECK(back.config[0].second == "grow,small");
  // The per-agent summary counts the shapes: one run each, the cheaper first.
  const AgentSummary* grow = find_agent(written.agents, "grow");
  REQUIRE(grow != nullptr);
  CHECK(grow->deployed_macs.n == 2);
  CHECK(grow->deployed_macs.mean == doctest::Approx((1216.0 + 8576.0) / 2.0));
  REQUIRE(grow->deployed_shapes.size() == 2);
  CHECK(grow->deployed_shapes[0] == std::make_pair(std::string("2x32-relu"), std::size_t{1}));
  CHECK(grow->deployed_shapes[1].first == "3x64-relu");
}
