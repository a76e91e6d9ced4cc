#include "report/study_contents.h"

#include <utility>

#include "report/report_claims.h"
#include "common/stats.h"

namespace nasdqn_app {
namespace {

std::vector<PairComparison> pairs_of(const std::vector<AgentSummary>& agents, const BootstrapConfig& bootstrap) {
  // The pairs that answer the study's questions: the search against its control, the
  // transfer against the paper's switch, the transfer against each fixed
  // network; then the growing network against each fixed one it could have
  // been, and the race against its random control.
  const char* const kPairs[][2] = {{"nas", "random"},       {"nas-fp", "random-fp"}, {"nas-fp", "nas"},
                                   {"random-fp", "random"},  {"nas-fp", "small"},     {"nas-fp", "medium"},
                                   {"nas-fp", "large"},      {"nas", "medium"},       {"grow", "small"},
                                   {"grow", "medium"},       {"grow", "large"},       {"race", "random-race"}};
  std::vector<PairComparison> out;
  for (const auto& pair : kPairs) {
    const AgentSummary* a = find_agent(agents, pair[0]);
    const AgentSummary* b = find_agent(agents, pair[1]);
    if (a == nullptr || b == nullptr) continue;
    PairComparison c;
    c.a = pair[0];
    c.b = pair[1];
    c.runs_a = a->final_mean.values.size();
    c.runs_b = b->final_mean.values.size();
    c.p = probability_greater(a->final_mean.values, b->final_mean.values);
    // One bootstrap seed per pair, so a pair's interval does not depend on
    // which other agents were run.
    BootstrapConfig config = bootstrap;
    config.seed = bootstrap.seed ^ label_hash(std::string("P(") + pair[0] + ">" + pair[1] + ")");
    const Interval ci = bootstrap_probability_greater_ci(a->final_mean.values, b->final_mean.values, config);
    c.ci_lo = ci.lo;
    c.ci_hi = ci.hi;
    c.greedy_runs_a = a->greedy_mean.values.size();
    c.greedy_runs_b = b->greedy_mean.values.size();
    c.p_greedy = probability_greater(a->greedy_mean.values, b->greedy_mean.values);
    config.seed = bootstrap.seed ^ label_hash(std::string("P_greedy(") + pair[0] + ">" + pair[1] + ")");
    const Interval greedy_ci = bootstrap_probability_greater_ci(a->greedy_mean.values, b->greedy_mean.values, config);
    c.greedy_ci_lo = greedy_ci.lo;
    c.greedy_ci_hi = greedy_ci.hi;
    out.push_back(c);
  }
  return out;
}

// The claims with nas-fp and random-fp in the roles of nas and random:
// the same rules, applied to the agents whose switches keep what was
// learned.
std::vector<ClaimSet> claim_sets_of(const ReportContents& report) {
  std::vector<ClaimSet> sets;
  ClaimSet paper;
  paper.transfer = "overlap (the paper's)";
  paper.nas = "nas";
  paper.random = "random";
  paper.claims = report.claims;
  sets.push_back(paper);
  if (find_agent(report.agents, "nas-fp") == nullptr) return sets;
  std::vector<AgentSummary> swapped;
  for (const AgentSummary& a : report.agents) {
    if (a.agent == "nas" || a.agent == "random") continue;
    AgentSummary copy = a;
    if (copy.agent == "nas-fp") copy.agent = "nas";
    if (copy.agent == "random-fp") copy.agent = "random";
    swapped.push_back(copy);
  }
  ClaimSet fp;
  fp.transfer = "preserve+distill";
  fp.nas = "nas-fp";
  fp.random = "random-fp";
  fp.claims = judge_claims(swapped, report.options.claims);
  sets.push_back(fp);
  return sets;
}

}  // namespace

ScenarioResult scenario_result_of(const std::string& name, ReportContents report, const Yardstick& yardstick) {
  ScenarioResult s;
  s.name = name;
  s.yardstick = yardstick;
  s.report = std::move(report);
  s.pairs = pairs_of(s.report.agents, s.report.options.bootstrap);
  s.claim_sets = claim_sets_of(s.report);
  return s;
}

}  // namespace nasdqn_app
