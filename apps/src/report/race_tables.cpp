#include "report/race_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "report/report_format.h"
#include "report/report_tables.h"
#include "common/stats.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<const RunMetrics*> runs_of(const ReportContents& r, const std::string& agent) {
  std::vector<const RunMetrics*> out;
  for (const RunMetrics& m : r.run_metrics) {
    if (m.agent == agent) out.push_back(&m);
  }
  return out;
}

MetricSummary summary_of(const ReportContents& r, const std::string& agent, const char* metric,
                         const std::vector<double>& values) {
  BootstrapConfig c = r.options.bootstrap;
  c.seed = c.seed ^ label_hash(agent + "/" + metric);
  return summarise_metric(values, c);
}

// The fixed network with the highest mean greedy return: the one a search
// has to match.
const AgentSummary* best_fixed(const ReportContents& r) {
  const AgentSummary* best = nullptr;
  for (const char* name : {"small", "medium", "large"}) {
    const AgentSummary* a = find_agent(r.agents, name);
    if (a == nullptr || a->greedy_mean.n == 0) continue;
    if (best == nullptr || a->greedy_mean.mean > best->greedy_mean.mean) best = a;
  }
  return best;
}

std::string count_text(std::size_t n, std::size_t of) { return std::to_string(n) + " of " + std::to_string(of); }

}  // namespace

const char* const kRaceCourseNote =
    "How each race went. Promotions: evaluations whose winner was a challenger, per run. After/before: mean return "
    "of the episodes after a promotion over the episodes before it (the switch window of the report's switch "
    "cost). Tandem gap: at every evaluation after the first, the acting incumbent's evaluation mean minus the best "
    "challenger's, which learned from the same minibatches without acting; mean over the evaluations, then over "
    "the runs (positive: the network that acted is ahead). Deployed the best: runs whose deployed network has the "
    "highest greedy mean of its final candidates on the report's 100 states, and the mean shortfall of the others.";

const char* const kCheaperChoiceNote =
    "Cheaper choices among each run's final candidates (a grow run's kept rungs), applied after the run to what it "
    "recorded; they do not change the run. Smallest within 2%: the smallest candidate whose final evaluation is "
    "within 2% of the range from the random policy to the best (deploy.smallest_within = 2). Cost-weighted: the "
    "highest evaluation - w x MACs / 1000, with w per run such that the best candidate's whole cost is worth 2% "
    "of that range (w = 0.02 x (best - random) / (its MACs / 1000)). Return and cost are the chosen network's "
    "greedy mean on the report's 100 states and its MACs per action, against the scenario's best fixed network; "
    "the target is at most half its cost at 98% of its return.";

const char* const kParetoNote =
    "The return-cost Pareto set of the final candidates: each shape any run ended with as a candidate, its MACs "
    "per action and its mean greedy return on the report's 100 states over the runs that ended with it; listed "
    "when no other shape of the same agent is as cheap and better on average.";

TextTable race_course_table(const ReportContents& r) {
  TextTable t;
  t.header = {"agent", "runs", "promotions per run [95% CI]", "after/before [95% CI]", "tandem gap [95% CI]",
              "deployed the best", "shortfall of the others"};
  for (const AgentSummary& a : r.agents) {
    const std::vector<const RunMetrics*> runs = runs_of(r, a.agent);
    std::vector<double> promotions, gaps, shortfalls;
    std::size_t race_runs = 0, judged = 0, best = 0;
    for (const RunMetrics* m : runs) {
      if (!m->race.present) continue;
      ++race_runs;
      promotions.push_back(static_cast<double>(m->race.promotions));
      gaps.push_back(m->race.tandem_gap);
      const int deployed = kept_index_of(m->kept, m->deployed_arch);
      const int top = kept_best_on_report(m->kept);
      if (deployed < 0 || top < 0) continue;
      ++judged;
      const double gap = m->kept.networks[static_cast<std::size_t>(top)].greedy_mean -
                         m->kept.networks[static_cast<std::size_t>(deployed)].greedy_mean;
      if (deployed == top || gap <= 0.0) {
        ++best;
      } else {
        shortfalls.push_back(gap);
      }
    }
    if (race_runs == 0) continue;
    const MetricSummary shortfall = summary_of(r, a.agent, "race_shortfall", shortfalls);
    t.rows.push_back({a.label, std::to_string(race_runs),
                      mean_ci_text(summary_of(r, a.agent, "race_promotions", promotions)),
                      mean_ci_text(a.switch_ratio), mean_ci_text(summary_of(r, a.agent, "race_tandem_gap", gaps)),
                      count_text(best, judged), shortfall.n == 0 ? std::string("n/a") : fmt_num(shortfall.mean)});
  }
  return t;
}

TextTable cheaper_choice_table(const ReportContents& r) {
  TextTable t;
  const AgentSummary* fixed = best_fixed(r);
  double fixed_macs = kNaN;
  if (fixed != nullptr) fixed_macs = fixed->deployed_macs.n > 0 ? fixed->deployed_macs.mean : kNaN;
  const std::string reference = fixed == nullptr ? std::string("best fixed") : fixed->agent;
  t.header = {"agent", "choice", "runs", "MACs per action (mean)", "greedy mean [95% CI]",
              "return, % of " + reference, "cost, % of " + reference, "half the cost at 98%"};
  for (const AgentSummary& a : r.agents) {
    const std::vector<const RunMetrics*> runs = runs_of(r, a.agent);
    struct Rule {
      const char* name;
      int (*pick)(const KeptNetworks&);
    };
    const Rule rules[] = {
        {"deployed", nullptr},
        {"smallest within 2%", [](const KeptNetworks& k) { return kept_smallest_within(k, kSmallestWithinPercent); }},
        {"cost-weighted, 2% rule",
         [](const KeptNetworks& k) { return kept_cost_weighted(k, cost_weight_rule(k, kCostRuleShare)); }},
    };
    bool any = false;
    for (const RunMetrics* m : runs) any = any || !m->kept.networks.empty();
    if (!any) continue;
    for (const Rule& rule : rules) {
      std::vector<double> greedy;
      double macs_sum = 0.0;
      for (const RunMetrics* m : runs) {
        if (m->kept.networks.empty()) continue;
        // The run's own deployment (a grow run deploys its final network
        // unless a deployment rule picked a kept one), as the headline has it.
        double g = m->greedy_mean, macs = m->deployed_macs;
        if (rule.pick != nullptr) {
          const int k = rule.pick(m->kept);
          if (k < 0) continue;
          g = m->kept.networks[static_cast<std::size_t>(k)].greedy_mean;
          macs = m->kept.networks[static_cast<std::size_t>(k)].macs;
        }
        if (!std::isfinite(g) || !std::isfinite(macs)) continue;
        greedy.push_back(g);
        macs_sum += macs;
      }
      if (greedy.empty()) continue;
      const MetricSummary g = summary_of(r, a.agent, rule.name, greedy);
      const double macs = macs_sum / static_cast<double>(greedy.size());
      const double ret_pct = fixed == nullptr ? kNaN : 100.0 * g.mean / fixed->greedy_mean.mean;
      const double cost_pct = 100.0 * macs / fixed_macs;
      const bool known = std::isfinite(ret_pct) && std::isfinite(cost_pct);
      t.rows.push_back({a.label, rule.name, std::to_string(greedy.size()), fmt_num(macs), mean_ci_text(g),
                        known ? fmt_num(ret_pct) + "%" : std::string("n/a"),
                        known ? fmt_num(cost_pct) + "%" : std::string("n/a"),
                        !known ? std::string("n/a") : (cost_pct <= 50.0 && ret_pct >= 98.0 ? "met" : "missed")});
    }
  }
  return t;
}

std::vector<ParetoShape> pareto_shapes(const ReportContents& r, const std::string& agent) {
  std::map<std::string, ParetoShape> shapes;
  for (const RunMetrics* m : runs_of(r, agent)) {
    for (const KeptNetwork& n : m->kept.networks) {
      if (!std::isfinite(n.greedy_mean)) continue;
      ParetoShape& s = shapes[n.arch];
      s.arch = n.arch;
      s.macs = n.macs;
      s.mean_greedy += n.greedy_mean;  // a sum until below
      ++s.runs;
    }
  }
  for (auto& entry : shapes) entry.second.mean_greedy /= static_cast<double>(entry.second.runs);
  std::vector<ParetoShape> front;
  for (const auto& [name, s] : shapes) {
    bool dominated = false;
    for (const auto& [other_name, o] : shapes) {
      if (other_name != name && o.macs <= s.macs && o.mean_greedy > s.mean_greedy) dominated = true;
    }
    if (!dominated) front.push_back(s);
  }
  std::sort(front.begin(), front.end(), [](const ParetoShape& x, const ParetoShape& y) {
    return x.macs != y.macs ? x.macs < y.macs : x.arch < y.arch;
  });
  return front;
}

TextTable pareto_table(const ReportContents& r) {
  TextTable t;
  t.header = {"agent", "shape", "MACs per action", "runs that ended with it", "mean greedy return"};
  for (const AgentSummary& a : r.agents) {
    for (const ParetoShape& s : pareto_shapes(r, a.agent)) {
      t.rows.push_back({a.label, s.arch, fmt_num(s.macs), std::to_string(s.runs), fmt_num(s.mean_greedy)});
    }
  }
  return t;
}

}  // namespace nasdqn_app
