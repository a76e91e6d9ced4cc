#include "report/report_summaries.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/deployed_network.h"
#include "report/report_agents.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename Get>
std::vector<double> collect(const std::vector<const RunMetrics*>& runs, Get get) {
  std::vector<double> out;
  for (const RunMetrics* r : runs) out.push_back(get(*r));
  return out;
}

BootstrapConfig seeded(const BootstrapConfig& base, const std::string& agent, const char* metric) {
  BootstrapConfig c = base;
  c.seed = base.seed ^ label_hash(agent + "/" + metric);
  return c;
}

void summarise_switch_cost(const std::vector<const RunMetrics*>& runs, const BootstrapConfig& bootstrap,
                           AgentSummary* a) {
  std::vector<const RunMetrics*> with_decisions;
  for (const RunMetrics* r : runs) {
    if (r->has_switch_cost) with_decisions.push_back(r);
  }
  const auto counted = [](const RunMetrics& r) { return static_cast<double>(r.switch_cost.switches.size()); };
  a->switches_counted =
      summarise_metric(collect(with_decisions, counted), seeded(bootstrap, a->agent, "switches_counted"));
  a->switch_dip = summarise_metric(collect(with_decisions, [](const RunMetrics& r) { return r.switch_cost.mean_dip; }),
                                   seeded(bootstrap, a->agent, "switch_dip"));
  a->switch_ratio = summarise_metric(collect(with_decisions, [](const RunMetrics& r) { return r.switch_cost.ratio; }),
                                     seeded(bootstrap, a->agent, "switch_ratio"));
  a->switch_recovery =
      summarise_metric(collect(with_decisions, [](const RunMetrics& r) { return r.switch_cost.median_recovery; }),
                       seeded(bootstrap, a->agent, "switch_recovery"));
  a->switch_never_recovered = summarise_metric(
      collect(with_decisions,
              [](const RunMetrics& r) {
                return r.switch_cost.switches.empty() ? kNaN : static_cast<double>(r.switch_cost.never_recovered);
              }),
      seeded(bootstrap, a->agent, "switch_never_recovered"));
  for (const RunMetrics* r : with_decisions) {
    for (const SwitchCost& s : r->switch_cost.switches) a->switch_dips.push_back(s.dip);
  }
}

void summarise_deployed(const std::vector<const RunMetrics*>& runs, const BootstrapConfig& bootstrap,
                        AgentSummary* a) {
  a->deployed_macs = summarise_metric(collect(runs, [](const RunMetrics& r) { return r.deployed_macs; }),
                                      seeded(bootstrap, a->agent, "deployed_macs"));
  std::vector<std::pair<std::string, std::size_t>> shapes;
  std::vector<double> macs;  // of each shape, to order equal counts by cost
  for (const RunMetrics* r : runs) {
    if (r->deployed_arch.empty()) continue;
    std::size_t k = 0;
    while (k < shapes.size() && shapes[k].first != r->deployed_arch) ++k;
    if (k == shapes.size()) {
      shapes.emplace_back(r->deployed_arch, 0);
      macs.push_back(std::isnan(r->deployed_macs) ? std::numeric_limits<double>::infinity() : r->deployed_macs);
    }
    ++shapes[k].second;
  }
  std::vector<std::size_t> order(shapes.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    if (shapes[x].second != shapes[y].second) return shapes[x].second > shapes[y].second;
    if (macs[x] != macs[y]) return macs[x] < macs[y];
    return shapes[x].first < shapes[y].first;
  });
  for (const std::size_t k : order) a->deployed_shapes.push_back(shapes[k]);
}

}  // namespace

RunMetrics compute_run_metrics(const RunData& run, const MetricsConfig& config) {
  RunMetrics m;
  m.agent = run.agent;
  m.seed = run.seed;
  m.episodes = run.returns.size();
  const FinalReturnStats f = final_return_stats(run.returns, config.final_window);
  m.final_mean = f.mean;
  m.final_std = f.std;
  m.final_count = f.count;
  m.peak = peak_return(run.returns);
  m.episodes_to_threshold = episodes_to_threshold(run.returns, config.rolling_window, config.threshold);
  m.train_seconds = run.summary.train_seconds;
  m.switch_seconds = run.summary.switch_seconds;
  m.greedy_mean = run.summary.greedy_mean;
  m.greedy_std = run.summary.greedy_std;
  m.files = {run.has_episodes, run.has_decisions, run.has_run_json};
  m.deployed_arch = run.summary.deployed_arch;
  m.deployed_macs = run.summary.deployed_macs;
  complete_deployed_network(m.agent, &m.deployed_arch, &m.deployed_macs);
  // Without episodes a decisions file says nothing about return: "unknown",
  // not "no switch counted".
  m.has_switch_cost = run.has_decisions && run.has_episodes;
  if (m.has_switch_cost) m.switch_cost = run_switch_cost(run.returns, run.decisions, config.switch_cost);
  m.updates = run.decisions.size();
  for (const DecisionRow& d : run.decisions) m.switches += d.switched ? 1u : 0u;
  m.kept = run.summary.kept;
  m.diverged_episode = run.summary.diverged_episode;
  std::vector<RaceCheckRow> checks;
  for (const DecisionRow& d : run.decisions) {
    if (d.race_check) checks.push_back({d.episode, d.previous, d.chosen, d.candidates, d.candidate_evals});
  }
  m.race = race_run_stats(checks);
  return m;
}

MetricSummary summarise_metric(const std::vector<double>& values, const BootstrapConfig& config) {
  MetricSummary s;
  for (const double v : values) {
    if (std::isfinite(v)) s.values.push_back(v);
  }
  s.n = s.values.size();
  s.mean = mean_of(s.values);
  s.std = sample_std(s.values);
  s.iqm = interquartile_mean(s.values);
  s.min = s.values.empty() ? kNaN : *std::min_element(s.values.begin(), s.values.end());
  s.max = s.values.empty() ? kNaN : *std::max_element(s.values.begin(), s.values.end());
  s.ci_lo = kNaN;
  s.ci_hi = kNaN;
  if (s.n >= 2) {
    const Interval ci = bootstrap_mean_ci(s.values, config);
    s.ci_lo = ci.lo;
    s.ci_hi = ci.hi;
  }
  return s;
}

std::vector<AgentSummary> summarise_agents(const std::vector<RunMetrics>& runs,
                                           const BootstrapConfig& bootstrap) {
  std::vector<std::string> names;
  for (const RunMetrics& r : runs) names.push_back(r.agent);
  const std::vector<std::string> agents = ordered_agents(names);

  std::vector<AgentSummary> out;
  for (const std::string& agent : agents) {
    std::vector<const RunMetrics*> mine;
    for (const RunMetrics& r : runs) {
      if (r.agent == agent) mine.push_back(&r);
    }
    std::sort(mine.begin(), mine.end(), [](const RunMetrics* a, const RunMetrics* b) { return a->seed < b->seed; });
    std::vector<const RunMetrics*> with_episodes;
    for (const RunMetrics* r : mine) {
      if (r->episodes > 0) with_episodes.push_back(r);
    }

    AgentSummary a;
    a.agent = agent;
    a.label = agent_label(agent);
    a.colour = agent_colour(agent, agents);
    for (const RunMetrics* r : mine) a.seeds.push_back(r->seed);
    a.runs_with_episodes = with_episodes.size();
    a.final_mean = summarise_metric(collect(with_episodes, [](const RunMetrics& r) { return r.final_mean; }),
                                    seeded(bootstrap, agent, "final_mean"));
    a.final_std = summarise_metric(collect(with_episodes, [](const RunMetrics& r) { return r.final_std; }),
                                   seeded(bootstrap, agent, "final_std"));
    a.peak = summarise_metric(collect(with_episodes, [](const RunMetrics& r) { return r.peak; }),
                              seeded(bootstrap, agent, "peak"));
    a.episodes_to_threshold = summarise_metric(
        collect(with_episodes,
                [](const RunMetrics& r) {
                  return r.episodes_to_threshold ? static_cast<double>(*r.episodes_to_threshold) : kNaN;
                }),
        seeded(bootstrap, agent, "episodes_to_threshold"));
    a.reached = a.episodes_to_threshold.n;
    a.train_seconds = summarise_metric(collect(mine, [](const RunMetrics& r) { return r.train_seconds; }),
                                       seeded(bootstrap, agent, "train_seconds"));
    a.switch_seconds = summarise_metric(collect(mine, [](const RunMetrics& r) { return r.switch_seconds; }),
                                        seeded(bootstrap, agent, "switch_seconds"));
    a.switch_fraction = summarise_metric(collect(mine,
                                                 [](const RunMetrics& r) {
                                                   return r.train_seconds > 0.0 ? r.switch_seconds / r.train_seconds
                                                                                : kNaN;
                                                 }),
                                         seeded(bootstrap, agent, "switch_fraction"));
    a.greedy_mean = summarise_metric(collect(mine, [](const RunMetrics& r) { return r.greedy_mean; }),
                                     seeded(bootstrap, agent, "greedy_mean"));
    summarise_switch_cost(mine, bootstrap, &a);
    summarise_deployed(mine, bootstrap, &a);
    for (const RunMetrics* r : with_episodes) {
      if (r->episodes_to_threshold) {
        a.ett_censored.push_back(static_cast<double>(*r->episodes_to_threshold));
      } else {
        a.ett_censored.push_back(static_cast<double>(r->episodes + 1));
        ++a.censored;
      }
    }
    out.push_back(a);
  }

  const AgentSummary* nas = find_agent(out, "nas");
  for (AgentSummary& a : out) {
    a.p_nas_beats = (nas == nullptr || a.agent == "nas") ? kNaN
                                                          : probability_greater(nas->final_mean.values, a.final_mean.values);
  }
  return out;
}

const AgentSummary* find_agent(const std::vector<AgentSummary>& agents, const std::string& name) {
  for (const AgentSummary& a : agents) {
    if (a.agent == name) return &a;
  }
  return nullptr;
}

}  // namespace nasdqn_app
