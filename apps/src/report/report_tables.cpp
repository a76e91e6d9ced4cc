#include "report/report_tables.h"

#include <cmath>

#include "report/cost_plane.h"
#include "report/published_results.h"
#include "report/report_format.h"
#include "report/transfer_table.h"

namespace nasdqn_app {
namespace {

// A cell that reads as a number: a digit first (after an opening bracket
// and a sign), a percentage, a "mean [CI]" or a bare "[lo, hi]" included;
// "n/a", "never" and empty cells say nothing.
bool reads_as_number(const std::string& cell) {
  std::size_t i = 0;
  if (i < cell.size() && (cell[i] == '[' || cell[i] == '(')) ++i;
  if (i < cell.size() && (cell[i] == '-' || cell[i] == '+')) ++i;
  return i < cell.size() && cell[i] >= '0' && cell[i] <= '9';
}

// Cells that stand for a missing number: a run that never reached the
// threshold, a metric that does not apply.
bool is_blank_cell(const std::string& cell) { return cell.empty() || cell == "n/a" || cell == "never"; }

// Numbers align right so their digits line up; text (agent names, verdicts,
// rules) aligns left. A column is numeric when it has a number and every
// other cell is blank.
bool numeric_column(const std::vector<std::vector<std::string>>& rows, std::size_t column) {
  bool any = false;
  for (const auto& row : rows) {
    if (column >= row.size() || is_blank_cell(row[column])) continue;
    if (!reads_as_number(row[column])) return false;
    any = true;
  }
  return any;
}

std::string optional_count(const std::optional<std::size_t>& v) {
  return v ? std::to_string(*v) : std::string();
}

// Empty cells for a run without a decisions (or episodes) file; the count
// is 0, not empty, for a run that has both but no counted switch.
std::string switch_cost_csv(const RunMetrics& m) {
  if (!m.has_switch_cost) return ",,,,";
  const RunSwitchCost& c = m.switch_cost;
  return std::to_string(c.switches.size()) + "," + csv_number(c.mean_dip) + "," + csv_number(c.ratio) + "," +
         csv_number(c.median_recovery) + "," + (c.switches.empty() ? std::string() : std::to_string(c.never_recovered));
}

// The per-run counts are whole numbers; their sum over the runs is exact.
std::string summed_count(const MetricSummary& m) {
  double sum = 0.0;
  for (const double v : m.values) sum += v;
  return fmt_num(sum);
}

}  // namespace

std::string summary_csv(const ReportContents& report) {
  std::string out = std::string(kSummaryCsvHeader) + "\n";
  for (const RunMetrics& m : report.run_metrics) {
    out += csv_field(m.agent) + "," + std::to_string(m.seed) + "," + csv_number(m.final_mean) + "," +
           csv_number(m.final_std) + "," + csv_number(m.peak) + "," + optional_count(m.episodes_to_threshold) + "," +
           csv_number(m.train_seconds) + "," + csv_number(m.switch_seconds) + "," + csv_number(m.greedy_mean) + "," +
           switch_cost_csv(m) + "," + csv_number(m.diverged_episode) + "\n";
  }
  return out;
}

std::vector<std::string> metric_table_header() {
  return {"agent", "runs", "mean \u00b1 std", "95% CI of mean", "IQM", "min", "max"};
}

std::vector<std::vector<std::string>> metric_table_rows(const ReportContents& report, const MetricColumn& metric) {
  std::vector<std::vector<std::string>> rows;
  const bool ett = std::string(metric.key) == "episodes_to_threshold";
  for (const AgentSummary& a : report.agents) {
    const MetricSummary& m = a.*metric.member;
    const std::string runs = ett ? std::to_string(a.reached) + " of " + std::to_string(a.runs_with_episodes) + " reached"
                                 : std::to_string(m.n);
    rows.push_back({a.label, runs, fmt_pm(m.mean, m.std), fmt_interval(m.ci_lo, m.ci_hi), fmt_num(m.iqm),
                    fmt_num(m.min), fmt_num(m.max)});
  }
  return rows;
}

std::vector<std::string> run_table_header() {
  return {"agent", "seed", "episodes", "final_mean", "final_std", "peak", "episodes_to_threshold", "train_seconds",
          "switch_seconds", "updates", "switches", "greedy_mean", "greedy_std"};
}

std::vector<std::vector<std::string>> run_table_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < report.run_metrics.size(); ++i) {
    const RunMetrics& m = report.run_metrics[i];
    rows.push_back({m.agent, std::to_string(m.seed), std::to_string(m.episodes), fmt_num(m.final_mean),
                    fmt_num(m.final_std), fmt_num(m.peak),
                    m.episodes_to_threshold ? std::to_string(*m.episodes_to_threshold) : std::string("never"),
                    fmt_num(m.train_seconds), fmt_num(m.switch_seconds),
                    m.files.decisions ? std::to_string(m.updates) : std::string("n/a"),
                    m.files.decisions ? std::to_string(m.switches) : std::string("n/a"), fmt_num(m.greedy_mean),
                    fmt_num(m.greedy_std)});
  }
  return rows;
}

std::vector<std::string> switch_cost_table_header() {
  return {"agent", "runs", "switches counted", "mean dip \u00b1 std", "95% CI of mean dip", "after/before",
          "95% CI of after/before", "median recovery (episodes)", "never recovered"};
}

std::vector<std::vector<std::string>> switch_cost_table_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (const AgentSummary& a : report.agents) {
    const MetricSummary& counted = a.switches_counted;
    const std::string total = counted.n == 0 ? std::string("n/a") : summed_count(counted);
    const MetricSummary& never_recovered = a.switch_never_recovered;
    const std::string never =
        never_recovered.n == 0 ? std::string("n/a") : summed_count(never_recovered) + " of " + total;
    rows.push_back({a.label, std::to_string(counted.n), total, fmt_pm(a.switch_dip.mean, a.switch_dip.std),
                    fmt_interval(a.switch_dip.ci_lo, a.switch_dip.ci_hi),
                    fmt_pm(a.switch_ratio.mean, a.switch_ratio.std),
                    fmt_interval(a.switch_ratio.ci_lo, a.switch_ratio.ci_hi),
                    fmt_pm(a.switch_recovery.mean, a.switch_recovery.std), never});
  }
  return rows;
}

std::vector<std::vector<std::string>> p_beat_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (const AgentSummary& a : report.agents) {
    if (a.agent == "nas") continue;
    rows.push_back({a.label, fmt_prob(a.p_nas_beats)});
  }
  return rows;
}

std::string summary_markdown(const ReportContents& report) {
  std::string out = "# NAS-DQN experiment summary\n\n";
  out += std::to_string(report.run_metrics.size()) + " runs of " + std::to_string(report.agents.size()) + " agents:";
  for (const AgentSummary& a : report.agents) {
    out += " " + a.label + " (" + std::to_string(a.seeds.size()) + (a.seeds.size() == 1 ? " seed)" : " seeds)");
  }
  out += ".\n\n## How the numbers are computed\n\n";
  for (const std::string& note : method_notes(report.options)) out += "- " + note + "\n";

  out += "\n## Claims of the paper, judged by these runs\n\n";
  for (const ClaimResult& c : report.claims) out += "- " + claim_line(c) + "\n";
  out += "\nHow each verdict follows from the numbers:\n\n";
  for (const ClaimResult& c : report.claims) out += "- (" + c.id + ") " + c.rule + "\n";

  out += "\n## Per-agent summary across seeds\n";
  for (const MetricColumn& metric : summary_metrics(report.options)) {
    out += "\n### " + metric.title + "\n\n";
    out += md_table(metric_table_header(), metric_table_rows(report, metric));
  }
  const std::vector<PublishedResult> published = published_dqn_results(report.options.gymnasium_id);
  if (!published.empty()) {
    out += "\n### Published DQN results on " + report.options.gymnasium_id + "\n\n" + std::string(kPublishedNote) +
           "\n\n";
    out += md_table(published_table_header(), published_table_rows(published));
  }
  out += "\n### P(NAS-DQN beats agent) on final_mean\n\n";
  if (find_agent(report.agents, "nas") == nullptr) {
    out += "No NAS-DQN runs.\n";
  } else {
    out += md_table({"agent", "P(NAS-DQN beats agent)"}, p_beat_rows(report));
  }

  out += "\n### Cost of a switch\n\n" + switch_cost_note(report.options) + "\n\n";
  out += md_table(switch_cost_table_header(), switch_cost_table_rows(report));
  const std::vector<std::vector<std::string>> transfers = transfer_table_rows(report);
  if (!transfers.empty()) {
    out += "\n### Transfer on a switch\n\n" + std::string(kTransferTableNote) + "\n\n";
    out += md_table(transfer_table_header(), transfers);
  }

  out += "\n### Cost per action of the deployed network\n\n" + std::string(kCostTableNote) + "\n\n";
  out += md_table(cost_table_header(), cost_table_rows(report));
  out += "\nFigure: `figures/cost_plane.svg`. " + cost_plane_caption(cost_plane_of(report, Yardstick{})) + "\n";

  out += "\n## Runs\n\n";
  out += md_table(run_table_header(), run_table_rows(report));

  if (!report.warnings.empty()) {
    out += "\n## Warnings\n\n";
    for (const std::string& w : report.warnings) out += "- " + w + "\n";
  }
  return out;
}

std::string md_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const std::string& h : header) out += " " + md_cell(h) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out += numeric_column(rows, i) ? "---:|" : "---|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const std::string& cell : row) out += " " + md_cell(cell) + " |";
    out += "\n";
  }
  return out;
}

std::string mean_ci_text(const MetricSummary& m) {
  return m.n == 0 ? std::string("n/a") : fmt_num(m.mean) + " " + fmt_interval(m.ci_lo, m.ci_hi);
}

std::vector<std::string> headline_header() {
  return {"agent", "runs", "final mean [95% CI]", "IQM", "greedy mean [95% CI]", "episodes to threshold [95% CI]",
          "reached"};
}

std::vector<std::vector<std::string>> headline_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (const AgentSummary& a : report.agents) {
    rows.push_back({a.label, std::to_string(a.runs_with_episodes), mean_ci_text(a.final_mean), fmt_num(a.final_mean.iqm),
                    mean_ci_text(a.greedy_mean), mean_ci_text(a.episodes_to_threshold),
                    std::to_string(a.reached) + "/" + std::to_string(a.runs_with_episodes)});
  }
  return rows;
}

}  // namespace nasdqn_app
