// What a race or grow run records about its candidates, read back for the
// report (race_record.h): the race's evaluations summed up (promotions and
// the tandem gap), the picks among the final candidates (the best on the
// report's evaluation, smallest-within, the cost-weighted rule), the
// run.json lists and decisions columns they come from, and the summary.json
// round trip that lets a committed study keep them.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "report/race_record.h"
#include "report/report_json.h"
#include "report/run_reader.h"
#include "report/summary_parse.h"

using namespace nasdqn_app;

namespace {

KeptNetworks four_candidates() {
  KeptNetworks k;
  k.random_return = 100.0;
  k.networks = {{"2x32-relu", 1216, 195.0, 196.0},
                {"3x64-relu", 8576, 198.0, 199.5},
                {"4x64-tanh", 12672, 199.0, 198.0},
                {"4x128-relu", 49920, 200.0, 199.0}};
  return k;
}

}  // namespace

TEST_CASE("race_record: promotions count checks won by a challenger; the tandem gap skips the first") {
  std::vector<RaceCheckRow> rows;
  rows.push_back({200, "2x32-relu", "3x64-relu", {"2x32-relu", "3x64-relu"}, {150.0, 160.0}});
  rows.push_back({400, "3x64-relu", "3x64-relu", {"2x32-relu", "3x64-relu", "4x128-relu"}, {170.0, 190.0, 180.0}});
  rows.push_back({600, "3x64-relu", "4x128-relu", {"3x64-relu", "4x128-relu"}, {185.0, 195.0}});
  const RaceRunStats s = race_run_stats(rows);
  CHECK(s.present);
  CHECK(s.checks == 3);
  CHECK(s.promotions == 2);
  REQUIRE(s.gap_checks == 2);
  // (190 - 180) and (185 - 195): the best challenger, not the first.
  CHECK(s.tandem_gap == doctest::Approx(0.0));
  CHECK_FALSE(race_run_stats({}).present);
  CHECK(std::isnan(race_run_stats({}).tandem_gap));
}

TEST_CASE("race_record: a non-finite evaluation is no challenger, and an unevaluated incumbent gives no gap") {
  std::vector<RaceCheckRow> rows;
  rows.push_back({200, "2x32-relu", "2x32-relu", {"2x32-relu"}, {150.0}});
  rows.push_back({400, "2x32-relu", "2x32-relu", {"2x32-relu", "3x64-relu"}, {170.0, std::nan("")}});
  rows.push_back({600, "2x32-relu", "2x32-relu", {"3x64-relu", "4x128-relu"}, {100.0, 90.0}});
  const RaceRunStats s = race_run_stats(rows);
  CHECK(s.promotions == 0);
  CHECK(s.gap_checks == 0);
  CHECK(std::isnan(s.tandem_gap));
}

TEST_CASE("race_record: the picks among the final candidates") {
  const KeptNetworks k = four_candidates();
  CHECK(kept_index_of(k, "4x64-tanh") == 2);
  CHECK(kept_index_of(k, "1x8-relu") == -1);
  CHECK(kept_best_on_report(k) == 1);
  // Range 100 (random) .. 200 (best): within 2% is >= 198, first 3x64;
  // within 5% is >= 195, the 2x32; within 0% only the best.
  CHECK(kept_smallest_within(k, 2.0) == 1);
  CHECK(kept_smallest_within(k, 5.0) == 0);
  CHECK(kept_smallest_within(k, 0.5) == 3);
  // w = 0.02 x 100 / 49.92: the 4x128's whole cost is worth 2 points.
  const double w = cost_weight_rule(k, 0.02);
  CHECK(w == doctest::Approx(2.0 / 49.92));
  // Scores: 195 - 0.049, 198 - 0.344, 199 - 0.508, 200 - 2.0: the 4x64.
  CHECK(kept_cost_weighted(k, w) == 2);
  CHECK(kept_cost_weighted(k, 0.0) == 3);
  CHECK(kept_cost_weighted(k, 1.0) == 0);
  KeptNetworks none;
  CHECK(kept_best_on_report(none) == -1);
  CHECK(kept_smallest_within(none, 2.0) == -1);
  CHECK(std::isnan(cost_weight_rule(none, 0.02)));
}

TEST_CASE("race_record: a best at or below random leaves no range, so only the best qualifies") {
  KeptNetworks k = four_candidates();
  k.random_return = 250.0;
  CHECK(kept_smallest_within(k, 50.0) == 3);
  CHECK(cost_weight_rule(k, 0.02) == 0.0);
}

TEST_CASE("race_record: run.json's kept lists are read, and a malformed list is refused whole") {
  RunData run;
  run.agent = "race";
  run.seed = 1;
  const std::string good =
      "{\"agent\": \"race\", \"seed\": 1, \"episodes_planned\": 2, \"episodes_done\": 2, \"switches\": 0, "
      "\"train_seconds\": 1, \"switch_seconds\": 0, \"finished\": true, \"kept_archs\": \"2x32-relu;4x128-relu\", "
      "\"kept_macs\": \"1216;49920\", \"kept_train_evals\": \"137.5;60.25\", \"kept_greedy_means\": \"150.5;64\", "
      "\"grow_random_return\": 98.5}";
  parse_run_json_text(good, "race-seed1-run.json", &run);
  REQUIRE(run.summary.kept.networks.size() == 2);
  CHECK(run.summary.kept.networks[1].arch == "4x128-relu");
  CHECK(run.summary.kept.networks[1].macs == 49920);
  CHECK(run.summary.kept.networks[0].train_eval == 137.5);
  CHECK(run.summary.kept.networks[0].greedy_mean == 150.5);
  CHECK(run.summary.kept.random_return == 98.5);
  CHECK(run.warnings.empty());

  RunData bad;
  bad.agent = "race";
  bad.seed = 1;
  std::string wrong_macs = good;
  wrong_macs.replace(wrong_macs.find("49920"), 5, "49921");
  parse_run_json_text(wrong_macs, "race-seed1-run.json", &bad);
  CHECK(bad.summary.kept.networks.empty());
  REQUIRE(bad.warnings.size() == 1);
  CHECK(bad.warnings[0].find("kept network 1") != std::string::npos);
}

TEST_CASE("race_record: the decisions' race columns, and a winner that did not race is refused") {
  const std::string header =
      "update,episode,previous,chosen,switched,race_check,candidates,candidate_evals,promoted\n";
  RunData run;
  run.agent = "race";
  run.seed = 1;
  parse_decisions_text(header + "1,200,2x32-relu,3x64-relu,1,1,2x32-relu;3x64-relu,150.5;160.25,1\n"
                                "2,400,3x64-relu,3x64-relu,0,1,2x32-relu;3x64-relu,nan;170,0\n",
                       "race-seed1-decisions.csv", &run);
  REQUIRE(run.decisions.size() == 2);
  CHECK(run.decisions[0].race_check);
  REQUIRE(run.decisions[0].candidates.size() == 2);
  CHECK(run.decisions[0].candidate_evals[1] == 160.25);
  CHECK(std::isnan(run.decisions[1].candidate_evals[0]));

  RunData bad;
  bad.agent = "race";
  bad.seed = 1;
  parse_decisions_text(header + "1,200,2x32-relu,3x64-relu,1,1,2x32-relu;4x64-relu,150.5;160.25,1\n",
                       "race-seed1-decisions.csv", &bad);
  CHECK(bad.decisions.empty());
  REQUIRE(bad.warnings.size() == 1);
  CHECK(bad.warnings[0].find("not among the candidates") != std::string::npos);
  RunData short_list;
  short_list.agent = "race";
  short_list.seed = 1;
  parse_decisions_text(header + "1,200,2x32-relu,3x64-relu,1,1,2x32-relu;3x64-relu,150.5,1\n",
                       "race-seed1-decisions.csv", &short_list);
  CHECK(short_list.decisions.empty());
}
