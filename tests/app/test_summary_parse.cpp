// summary.json read back (summary_parse.h): a hand-written file with every
// kind of value the writer produces, then the errors. The round trip of
// written summaries is checked byte for byte by test_study (a study
// rebuilt from summaries) and by the run_dir fuzz target (every metric).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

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
