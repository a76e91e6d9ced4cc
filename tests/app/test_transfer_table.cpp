// The "Transfer on a switch" table: pooled over every switch of every run
// of an agent, rows only for agents that switched.
#include <doctest/doctest.h>

#include "report/report_contents.h"
#include "report/transfer_table.h"

using namespace nasdqn_app;

namespace {
DecisionRow switch_row(bool exact, double rel, double rel_after, double agree, double agree_after, unsigned steps) {
  DecisionRow d;
  d.switched = true;
  d.transfer_mode = "preserve+distill";
  d.transfer_exact = exact;
  d.q_drift_rel_rmse = rel;
  d.q_drift_rel_rmse_after = rel_after;
  d.greedy_agreement = agree;
  d.greedy_agreement_after = agree_after;
  d.distill_steps = steps;
  return d;
}
}  // namespace

TEST_CASE("transfer table: pooled means per agent, refused counted apart, no row without switches") {
  ReportContents report;
  AgentSummary fp, fixed;
  fp.agent = "nas-fp";
  fp.label = "NAS-DQN (preserve+distill)";
  fixed.agent = "medium";
  fixed.label = "Fixed medium (3x64)";
  report.agents = {fp, fixed};
  RunData a, b, m;
  a.agent = b.agent = "nas-fp";
  m.agent = "medium";
  a.decisions = {switch_row(true, 0.0, 0.0, 1.0, 1.0, 0), DecisionRow{}};
  b.decisions = {switch_row(false, 0.8, 0.02, 0.4, 0.9, 2000)};
  DecisionRow refused = switch_row(false, 0.6, 0.2, 0.5, 0.7, 100);
  refused.switched = false;
  refused.refused = true;
  b.decisions.push_back(refused);
  m.decisions = {DecisionRow{}};  // an update that kept the network
  report.runs = {a, b, m};

  const auto rows = transfer_table_rows(report);
  REQUIRE(rows.size() == 1u);
  const auto& r = rows[0];
  REQUIRE(r.size() == transfer_table_header().size());
  CHECK(r[0] == "NAS-DQN (preserve+distill)");
  CHECK(r[1] == "2");                 // switches (the refused one is not one)
  CHECK(r[2] == "preserve+distill");
  CHECK(r[3] == "1");                 // exact
  CHECK(r[4] == "0.4667");            // (0 + 0.8 + 0.6) / 3
  CHECK(r[5] == "0.07333");           // (0 + 0.02 + 0.2) / 3
  CHECK(r[8] == "700");               // (0 + 2000 + 100) / 3
  CHECK(r[9] == "1");                 // refused
}
