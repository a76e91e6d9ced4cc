#include "report/study_contents.h"

#include <cmath>
#include <limits>

#include "cli/param_table.h"
#include "optimal/optimal_return.h"
#include "report/report_claims.h"
#include "report/run_reader.h"
#include "report/stats.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The scenario's pendulum from its config.json; the DP's three means.
Yardstick yardstick_of(const std::vector<std::pair<std::string, std::string>>& params) {
  nasdqn::TrainerConfig config;
  std::string ignored;
  for (const auto& kv : params) {
    if (kv.first.compare(0, 4, "env.") == 0) set_param(config, kv.first, kv.second, &ignored);
  }
  Yardstick y;
  const DpGrid grid;
  if (!dp_validate(config.env, grid, &ignored)) return y;
  const DpSolution solution = dp_solve(config.env, grid);
  y.optimal = dp_mean_return(solution, DpPolicy::kOptimal);
  y.zero_torque = dp_mean_return(solution, DpPolicy::kZeroTorque);
  y.random_action = dp_mean_return(solution, DpPolicy::kRandom);
  y.known = true;
  return y;
}

std::vector<PairComparison> pairs_of(const std::vector<AgentSummary>& agents) {
  // The pairs issue #13 names: the search against its control, the
  // transfer against the paper's switch, the transfer against each fixed
  // network.
  const char* const kPairs[][2] = {{"nas", "random"},     {"nas-fp", "random-fp"}, {"nas-fp", "nas"},
                                   {"random-fp", "random"}, {"nas-fp", "small"},     {"nas-fp", "medium"},
                                   {"nas-fp", "large"},    {"nas", "medium"}};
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

double percent_of_optimal(const Yardstick& y, double value) {
  if (!y.known || !std::isfinite(value) || !(y.optimal > 0.0)) return kNaN;
  return 100.0 * value / y.optimal;
}

bool assemble_study(const std::string& dir, const std::vector<std::string>& scenarios, const ReportOptions& options,
                    StudyContents* out, std::string* error) {
  out->scenarios.clear();
  for (const std::string& name : scenarios) {
    const std::string scenario_dir = dir + "/" + name;
    std::vector<RunData> runs;
    if (!read_runs(scenario_dir, &runs, error)) return false;
    if (runs.empty()) {
      *error = "no runs in " + scenario_dir + "/runs/";
      return false;
    }
    std::vector<std::pair<std::string, std::string>> params;
    std::string config_error;
    if (!read_config_params(scenario_dir, &params, &config_error)) {
      *error = scenario_dir + "/" + config_error;
      return false;
    }
    ScenarioResult s;
    s.name = name;
    s.yardstick = yardstick_of(params);
    s.report = assemble_report(std::move(runs), std::move(params), options);
    s.pairs = pairs_of(s.report.agents);
    s.claim_sets = claim_sets_of(s.report);
    out->scenarios.push_back(std::move(s));
  }
  return true;
}

}  // namespace nasdqn_app
