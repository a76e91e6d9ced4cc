#include "report/report_json.h"

#include <cmath>

#include "report/json_mini.h"

namespace nasdqn_app {
namespace {

std::string q(const std::string& s) { return json_string_literal(s); }
std::string num(double v) { return json_number_literal(v); }
// Per-run metrics are read back by summary_parse.h and computed on again.
std::string exact(double v) { return json_exact_number_literal(v); }

std::string number_array(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i > 0 ? ", " : "") + num(values[i]);
  return out + "]";
}

std::string metric_json(const MetricSummary& m) {
  const std::string values = number_array(m.values);
  return "{\"n\": " + std::to_string(m.n) + ", \"mean\": " + num(m.mean) + ", \"std\": " + num(m.std) +
         ", \"ci95\": [" + num(m.ci_lo) + ", " + num(m.ci_hi) + "], \"iqm\": " + num(m.iqm) + ", \"min\": " +
         num(m.min) + ", \"max\": " + num(m.max) + ", \"values\": " + values + "}";
}

std::string string_array(const std::vector<std::string>& items, const std::string& indent) {
  if (items.empty()) return "[]";
  std::string out = "[\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += indent + "  " + q(items[i]) + (i + 1 < items.size() ? ",\n" : "\n");
  }
  return out + indent + "]";
}

// null without a decisions or episodes file; else the counted switches one by one.
std::string run_switch_cost_json(const RunMetrics& m) {
  if (!m.has_switch_cost) return "null";
  const RunSwitchCost& c = m.switch_cost;
  std::string out = "{\"counted\": " + std::to_string(c.switches.size()) + ", \"excluded\": " +
                    std::to_string(c.excluded) + ", \"mean_dip\": " + exact(c.mean_dip) + ", \"ratio\": " +
                    exact(c.ratio) + ", \"median_recovery\": " + exact(c.median_recovery) + ", \"never_recovered\": " +
                    std::to_string(c.never_recovered) + ",\n      \"switches\": [";
  for (std::size_t i = 0; i < c.switches.size(); ++i) {
    const SwitchCost& s = c.switches[i];
    out += std::string(i > 0 ? ", " : "") + "{\"episode\": " + std::to_string(s.episode) + ", \"before\": " +
           exact(s.before) + ", \"after\": " + exact(s.after) + ", \"dip\": " + exact(s.dip) + ", \"ratio\": " +
           exact(s.ratio) + ", \"recovery\": " + (s.recovery ? std::to_string(*s.recovery) : std::string("null")) + "}";
  }
  return out + "]}";
}

// The list and its reference.
std::string kept_json(const KeptNetworks& k) {
  std::string out = "{\"random_return\": " + exact(k.random_return) + ", \"networks\": [";
  for (std::size_t i = 0; i < k.networks.size(); ++i) {
    const KeptNetwork& n = k.networks[i];
    out += std::string(i > 0 ? ", " : "") + "{\"arch\": " + q(n.arch) + ", \"macs\": " + exact(n.macs) +
           ", \"train_eval\": " + exact(n.train_eval) + ", \"greedy_mean\": " + exact(n.greedy_mean) + "}";
  }
  return out + "]}";
}

std::string race_json(const RaceRunStats& r) {
  return "{\"checks\": " + std::to_string(r.checks) + ", \"promotions\": " + std::to_string(r.promotions) +
         ", \"tandem_gap\": " + exact(r.tandem_gap) + ", \"gap_checks\": " + std::to_string(r.gap_checks) + "}";
}

// Members only runs of grow and race have; written only when there, so a
// summary of the other agents reads as it did before they existed.
std::string later_members_json(const RunMetrics& m) {
  std::string out;
  if (!m.kept.networks.empty()) out += ",\n     \"kept\": " + kept_json(m.kept);
  if (m.race.present) out += ",\n     \"race\": " + race_json(m.race);
  if (std::isfinite(m.diverged_episode)) out += ", \"diverged_episode\": " + exact(m.diverged_episode);
  return out;
}

}  // namespace

std::string summary_json(const ReportContents& r) {
  const ReportOptions& o = r.options;
  std::string out = "{\n";
  out += "  \"parameters\": {\"final_window\": " + std::to_string(o.metrics.final_window) +
         ", \"rolling_window\": " + std::to_string(o.metrics.rolling_window) + ", \"threshold\": " +
         exact(o.metrics.threshold) + ", \"switch_window\": " + std::to_string(o.metrics.switch_cost.window) +
         ", \"switch_tolerance\": " + num(o.metrics.switch_cost.tolerance) + ", \"bootstrap_resamples\": " + std::to_string(o.bootstrap.resamples) +
         ", \"confidence\": " + num(o.bootstrap.confidence) + "},\n";
  out += "  \"conventions\": {\n";
  out += "    \"run_final_std\": \"population (divisor n) over the final window\",\n";
  out += "    \"std\": \"sample standard deviation across runs (divisor n-1); null with one run\",\n";
  out += "    \"ci95\": \"percentile bootstrap of the mean, resampling runs; null with fewer than 2 runs\",\n";
  out += "    \"iqm\": \"interquartile mean with fractional weights for the boundary values\",\n";
  out += "    \"episodes_to_threshold\": \"statistics over the runs that reached the threshold only; see reached\",\n";
  out += "    \"switch_cost\": " + q(switch_cost_note(o)) + ",\n";
  out += "    \"notes\": " + string_array(method_notes(o), "    ") + "\n";
  out += "  },\n";

  out += "  \"config\": {";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    out += std::string(i > 0 ? ", " : "") + q(r.params[i].first) + ": " + q(r.params[i].second);
  }
  out += "},\n";

  out += "  \"agents\": [";
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const AgentSummary& a = r.agents[i];
    std::string seeds;
    for (std::size_t k = 0; k < a.seeds.size(); ++k) seeds += (k > 0 ? ", " : "") + std::to_string(a.seeds[k]);
    out += std::string(i > 0 ? "," : "") + "\n    {\"agent\": " + q(a.agent) + ", \"label\": " + q(a.label) +
           ", \"seeds\": [" + seeds + "], \"runs_with_episodes\": " + std::to_string(a.runs_with_episodes) +
           ", \"reached_threshold\": " + std::to_string(a.reached) + ",\n     \"p_nas_beats\": " +
           num(a.p_nas_beats) + ",\n     \"metrics\": {";
    const std::vector<MetricColumn> metrics = summary_metrics(o);
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      out += std::string(k > 0 ? "," : "") + "\n       " + q(metrics[k].key) + ": " + metric_json(a.*metrics[k].member);
    }
    out += ",\n       \"switch_fraction\": " + metric_json(a.switch_fraction);
    out += ",\n       \"switches_counted\": " + metric_json(a.switches_counted);
    out += ",\n       \"switch_dip\": " + metric_json(a.switch_dip);
    out += ",\n       \"switch_ratio\": " + metric_json(a.switch_ratio);
    out += ",\n       \"switch_recovery\": " + metric_json(a.switch_recovery);
    out += ",\n       \"switch_never_recovered\": " + metric_json(a.switch_never_recovered);
    out += ",\n       \"deployed_macs\": " + metric_json(a.deployed_macs);
    out += "},\n     \"switch_dips\": " + number_array(a.switch_dips) + ",\n     \"deployed_shapes\": {";
    for (std::size_t k = 0; k < a.deployed_shapes.size(); ++k) {
      out += std::string(k > 0 ? ", " : "") + q(a.deployed_shapes[k].first) + ": " +
             std::to_string(a.deployed_shapes[k].second);
    }
    out += "}}";
  }
  out += "\n  ],\n";

  out += "  \"claims\": [";
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    const ClaimResult& c = r.claims[i];
    out += std::string(i > 0 ? "," : "") + "\n    {\"id\": " + q(c.id) + ", \"claim\": " + q(c.claim) +
           ", \"verdict\": " + q(verdict_text(c.verdict)) + ", \"qualifier\": " + q(c.qualifier) +
           ",\n     \"evidence\": " + q(c.evidence) + ",\n     \"rule\": " + q(c.rule) + ",\n     \"line\": " +
           q(claim_line(c)) + "}";
  }
  out += "\n  ],\n";

  out += "  \"runs\": [";
  for (std::size_t i = 0; i < r.run_metrics.size(); ++i) {
    const RunMetrics& m = r.run_metrics[i];
    out += std::string(i > 0 ? "," : "") + "\n    {\"agent\": " + q(m.agent) + ", \"seed\": " +
           std::to_string(m.seed) + ", \"episodes\": " + std::to_string(m.episodes) + ", \"final_mean\": " +
           exact(m.final_mean) + ", \"final_std\": " + exact(m.final_std) + ", \"peak\": " + exact(m.peak) +
           ", \"episodes_to_threshold\": " +
           (m.episodes_to_threshold ? std::to_string(*m.episodes_to_threshold) : std::string("null")) +
           ", \"train_seconds\": " + exact(m.train_seconds) + ", \"switch_seconds\": " + exact(m.switch_seconds) +
           ", \"updates\": " + (m.files.decisions ? std::to_string(m.updates) : std::string("null")) +
           ", \"switches\": " + (m.files.decisions ? std::to_string(m.switches) : std::string("null")) +
           ", \"greedy_mean\": " + exact(m.greedy_mean) + ", \"greedy_std\": " + exact(m.greedy_std) +
           ", \"deployed_arch\": " + (m.deployed_arch.empty() ? std::string("null") : q(m.deployed_arch)) +
           ", \"deployed_macs\": " + exact(m.deployed_macs) + ", \"files\": {\"episodes\": " +
           (m.files.episodes ? "true" : "false") + ", \"decisions\": " + (m.files.decisions ? "true" : "false") +
           ", \"run_json\": " + (m.files.run_json ? "true" : "false") + "},\n     \"switch_cost\": " +
           run_switch_cost_json(m) + later_members_json(m) + "}";
  }
  out += "\n  ],\n";
  out += "  \"warnings\": " + string_array(r.warnings, "  ") + "\n";
  out += "}\n";
  return out;
}

}  // namespace nasdqn_app
