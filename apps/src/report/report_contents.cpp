#include "report/report_contents.h"

#include <algorithm>
#include <cmath>

#include "report/report_agents.h"
#include "report/report_format.h"

namespace nasdqn_app {
namespace {

void note_run_files(const RunData& run, std::vector<std::string>* warnings) {
  const std::string stem = run.agent + "-seed" + std::to_string(run.seed);
  for (const std::string& w : run.warnings) warnings->push_back(w);
  if (!run.has_episodes) warnings->push_back(stem + ": no usable episodes file; the run has no return metrics");
  // Only the agents that change architecture write decisions that matter.
  if (!run.has_decisions && agent_changes_architecture(run.agent)) {
    warnings->push_back(stem + ": no decisions file; no architecture updates are shown");
  }
  if (!run.has_run_json) {
    warnings->push_back(stem + ": no usable run.json; train_seconds and switch_seconds are unknown");
    return;
  }
  const RunSummaryFile& s = run.summary;
  if (s.has_finished && !s.finished) {
    warnings->push_back(stem + ": run not finished (" + fmt_num(s.episodes_done) + " of " +
                        fmt_num(s.episodes_planned) + " episodes); its metrics cover what was run");
  }
  if (run.has_episodes && std::isfinite(s.episodes_done) &&
      s.episodes_done != static_cast<double>(run.returns.size())) {
    warnings->push_back(stem + ": run.json says " + fmt_num(s.episodes_done) + " episodes done, the episodes file has " +
                        std::to_string(run.returns.size()));
  }
}

}  // namespace

ReportContents assemble_report(std::vector<RunData> runs,
                               std::vector<std::pair<std::string, std::string>> params,
                               const ReportOptions& options) {
  return assemble_report(std::move(runs), {}, std::move(params), options);
}

ReportContents assemble_report(std::vector<RunData> runs, std::vector<RunMetrics> kept,
                               std::vector<std::pair<std::string, std::string>> params,
                               const ReportOptions& options) {
  std::stable_sort(runs.begin(), runs.end(), [](const RunData& a, const RunData& b) {
    if (a.agent != b.agent) return agent_before(a.agent, b.agent);
    return a.seed < b.seed;
  });
  std::vector<RunMetrics> metrics;
  std::vector<std::string> warnings;
  for (const RunData& run : runs) {
    metrics.push_back(compute_run_metrics(run, options.metrics));
    note_run_files(run, &warnings);
  }
  for (RunMetrics& m : kept) metrics.push_back(std::move(m));
  std::stable_sort(metrics.begin(), metrics.end(), [](const RunMetrics& a, const RunMetrics& b) {
    if (a.agent != b.agent) return agent_before(a.agent, b.agent);
    return a.seed < b.seed;
  });
  // The agents and the claims from the metrics alone, as for a summary.json.
  ReportContents r = report_from_metrics(std::move(metrics), std::move(params), options);
  r.runs = std::move(runs);
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  r.warnings = std::move(warnings);
  return r;
}

ReportContents report_from_metrics(std::vector<RunMetrics> metrics,
                                   std::vector<std::pair<std::string, std::string>> params,
                                   const ReportOptions& options) {
  ReportContents r;
  r.options = options;
  r.params = std::move(params);
  r.run_metrics = std::move(metrics);
  r.agents = summarise_agents(r.run_metrics, options.bootstrap);
  r.claims = judge_claims(r.agents, options.claims);
  // A diverged run is said, never left a silent number.
  for (const RunMetrics& m : r.run_metrics) {
    if (!std::isfinite(m.diverged_episode)) continue;
    r.warnings.push_back(m.agent + "-seed" + std::to_string(m.seed) + " diverged" +
                         (m.diverged_episode > 0.0 ? " in episode " + fmt_num(m.diverged_episode) : std::string()) +
                         ": a NaN or Inf stopped it, and its metrics cover only the episodes before");
  }
  return r;
}

std::vector<MetricColumn> summary_metrics(const ReportOptions& o) {
  const std::string w = std::to_string(o.metrics.final_window);
  const std::string rw = std::to_string(o.metrics.rolling_window);
  return {
      {"final_mean", "final_mean: mean return over the last " + w + " episodes", &AgentSummary::final_mean},
      {"final_std", "final_std: std of returns over the last " + w + " episodes (lower = more stable)",
       &AgentSummary::final_std},
      {"peak", "peak: best single-episode return", &AgentSummary::peak},
      {"episodes_to_threshold",
       "episodes_to_threshold: first episode whose " + rw + "-episode mean exceeds " + fmt_num(o.metrics.threshold) +
           " (runs that reached it only)",
       &AgentSummary::episodes_to_threshold},
      {"train_seconds", "train_seconds: wall time of the training loop (s)", &AgentSummary::train_seconds},
      {"switch_seconds", "switch_seconds: wall time spent on architecture switches (s)", &AgentSummary::switch_seconds},
      {"greedy_mean",
       "greedy_mean: mean return of the final policy acting greedily, 100 episodes from the fixed evaluation seed",
       &AgentSummary::greedy_mean},
  };
}

std::vector<std::string> method_notes(const ReportOptions& o) {
  const std::string w = std::to_string(o.metrics.final_window);
  const std::string rw = std::to_string(o.metrics.rolling_window);
  const double tail = (1.0 - o.bootstrap.confidence) / 2.0;
  return {
      "Per run, final_mean and final_std are the mean and the POPULATION standard deviation (divisor n) of the "
      "returns of the last " + w + " episodes, or of all episodes when a run has fewer; peak is the largest "
      "single-episode return.",
      "Across runs (seeds), the value after \u00b1 is the SAMPLE standard deviation (divisor n-1); it is n/a with a "
      "single run.",
      "The " + fmt_percent(o.bootstrap.confidence) + " CI is a percentile bootstrap of the mean: " +
      std::to_string(o.bootstrap.resamples) + " resamples of the runs with replacement (indices from the library's "
      "PRNG, nasdqn::rng_from_seed with a fixed seed per agent and metric, so the interval is the same every time), "
      "then the " + fmt_percent(tail) + " and " + fmt_percent(1.0 - tail) + " quantiles of the resampled means "
      "(linear interpolation between order statistics). It is n/a with fewer than 2 runs, and with 3 runs it is "
      "simply their minimum to maximum (a resample of one value three times has probability 1/27 > 2.5%), so "
      "with few seeds read it as the spread of the runs, not as a precise interval.",
      "IQM is the interquartile mean: the mean of the middle 50% of the sorted values, where each value owns one "
      "unit of rank and the two values straddling the 25% and 75% ranks count by the part of their unit inside the "
      "middle half (n = 3: weights 1/4, 1, 1/4; n = 5: 0, 3/4, 1, 3/4, 0; n = 4k: the lowest and highest k dropped).",
      "episodes_to_threshold is the first episode e whose mean return over episodes e-" +
      std::to_string(o.metrics.rolling_window - 1) + "..e exceeds " + fmt_num(o.metrics.threshold) +
      " (strictly); it is empty for a run that never got there or has fewer than " + rw + " episodes. Each agent "
      "shows how many runs reached it, and its statistics are over those runs only; claim (b) explains how runs "
      "that never reached it enter the speed-up." + (o.threshold_note.empty() ? "" : " " + o.threshold_note),
      "P(NAS-DQN beats X) is the fraction of (NAS-DQN run, X run) pairs in which the NAS-DQN run has the higher "
      "final_mean; ties count 1/2.",
      "train_seconds and switch_seconds come from each run's run.json and are empty when that file is missing. Wall "
      "times depend on the machine and its load; compare them only between runs made together.",
      "greedy_mean (and greedy_std per run) is the network a finished run deploys (the one trained in its last "
      "interval, or for grow and race the one its deploy rule picks; the run's policy file) acting greedily "
      "(epsilon = 0) for 100 episodes of the run's pendulum, whose initial states come from the library's "
      "evaluation stream of the fixed seed 1: every run faces the same 100 states, none of them a training "
      "state. It is recorded in run.json when the run finishes (nasdqn evaluate --policy gives the same numbers) "
      "and is empty for unfinished runs.",
  };
}

std::string switch_cost_note(const ReportOptions& o) {
  const SwitchCostConfig& c = o.metrics.switch_cost;
  const std::string w = std::to_string(c.window);
  const std::string w1 = std::to_string(c.window > 0 ? c.window - 1 : 0);
  const std::string tol = fmt_percent(c.tolerance);
  return "For each architecture switch after episode e (a decisions row with switched = 1), "
         "before is the mean return of episodes e-" + w1 + "..e and after that of episodes e+1..e+" + w +
         "; dip = after - before. Per run, after/before is the mean of the afters over the mean of the befores "
         "(n/a when that mean before is not positive). Recovery is the first k >= 1 at which the mean of the last "
         "min(k, " + w + ") episodes after the switch reaches before - " + tol + " of |before|, looked for up to the "
         "next architecture update or the end of the run; a switch that never gets there counts as never recovered. "
         "Only switches with " + w + " episodes on both sides are counted (so none in the first or last " + w +
         " episodes, such as an update after the final episode). Per run: the mean dip, the ratio and the median "
         "recovery over the switches that recovered; per agent: mean \u00b1 sample std across runs with the "
         "bootstrap CI, and the totals of switches counted and never recovered.";
}

}  // namespace nasdqn_app
