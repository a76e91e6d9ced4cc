#include "report/study_report.h"

#include <cmath>

#include "host/host.h"
#include "report/report_claims.h"
#include "report/report_format.h"
#include "report/report_html.h"
#include "report/report_tables.h"
#include "svg/svg_plot.h"

namespace nasdqn_app {
namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string percent_ci(const Yardstick& y, const MetricSummary& m) {
  if (m.n == 0 || !y.known) return "n/a";
  return fmt_num(percent_of_optimal(y, m.mean)) + "% " +
         fmt_interval(percent_of_optimal(y, m.ci_lo), percent_of_optimal(y, m.ci_hi));
}

// The headline: one row per agent.
Table headline(const ScenarioResult& s) {
  Table t;
  t.header = {"agent", "runs", "final mean [95% CI]", "% of optimal", "IQM", "greedy mean [95% CI]",
              "greedy % of optimal", "episodes to threshold [95% CI]", "reached", "post-switch dip [95% CI]",
              "train s"};
  for (const AgentSummary& a : s.report.agents) {
    t.rows.push_back({a.label, std::to_string(a.runs_with_episodes), mean_ci_text(a.final_mean), percent_ci(s.yardstick, a.final_mean),
                 fmt_num(a.final_mean.iqm), mean_ci_text(a.greedy_mean), percent_ci(s.yardstick, a.greedy_mean),
                 mean_ci_text(a.episodes_to_threshold), std::to_string(a.reached) + "/" + std::to_string(a.runs_with_episodes),
                 mean_ci_text(a.switch_dip), fmt_num(a.train_seconds.mean)});
  }
  return t;
}

Table pairs_table(const ScenarioResult& s) {
  Table t;
  t.header = {"A", "B", "P(A's final mean > B's)", "runs"};
  for (const PairComparison& p : s.pairs) {
    t.rows.push_back({p.a, p.b, fmt_prob(p.p), std::to_string(p.runs_a) + " x " + std::to_string(p.runs_b)});
  }
  return t;
}

Table claims_table(const ScenarioResult& s) {
  Table t;
  t.header = {"claim", "transfer", "verdict", "the deciding numbers"};
  for (const ClaimSet& set : s.claim_sets) {
    for (const ClaimResult& c : set.claims) {
      t.rows.push_back({"(" + c.id + ") " + c.claim, set.transfer + " (" + set.nas + " vs " + set.random + ")",
                   verdict_phrase(c), c.evidence});
    }
  }
  return t;
}

std::string yardstick_line(const ScenarioResult& s) {
  if (!s.yardstick.known) return "optimal return unknown (no valid pendulum in config.json)";
  return "optimal mean return " + fmt_num(s.yardstick.optimal) + ", zero torque " + fmt_num(s.yardstick.zero_torque) +
         ", uniformly random actions " + fmt_num(s.yardstick.random_action) +
         " (dynamic programming on the scenario's pendulum, as `nasdqn optimal`)";
}

std::string as_markdown(const Table& t) { return md_table(t.header, t.rows); }
std::string as_html(const Table& t) { return html_table(t.header, t.rows); }

const char* const kProfileNote =
    "A performance profile: for each x, the fraction of the agent's runs whose final mean (last 100 "
    "episodes) reaches x; a curve further right and up is better everywhere (Agarwal et al. 2021).";

}  // namespace

std::string study_markdown(const StudyContents& study) {
  std::string out = "# Study report\n\n";
  for (const ScenarioResult& s : study.scenarios) {
    out += "## Scenario `" + s.name + "`\n\n" + yardstick_line(s) + ".\n\n" + as_markdown(headline(s)) + "\n";
    out += "P(A beats B): the fraction of (run of A, run of B) pairs in which A's final mean is higher (ties "
           "count half).\n\n" + as_markdown(pairs_table(s)) + "\n";
    out += "The paper's claims, per transfer mode:\n\n" + as_markdown(claims_table(s)) + "\n";
    out += "Figure: `figures/performance_profile_" + s.name + ".svg`. The scenario's full report: `" + s.name +
           "/report.html`.\n\n";
  }
  return out;
}

std::string study_csv(const StudyContents& study) {
  std::string out =
      "scenario,agent,runs,optimal,final_mean,final_ci_lo,final_ci_hi,final_pct_optimal,final_iqm,greedy_mean,"
      "greedy_ci_lo,greedy_ci_hi,greedy_pct_optimal,ett_mean,ett_ci_lo,ett_ci_hi,reached,dip_mean,dip_ci_lo,"
      "dip_ci_hi,train_seconds_mean\n";
  for (const ScenarioResult& s : study.scenarios) {
    for (const AgentSummary& a : s.report.agents) {
      const double opt = s.yardstick.known ? s.yardstick.optimal : std::nan("");
      out += csv_field(s.name) + "," + csv_field(a.agent) + "," + std::to_string(a.runs_with_episodes) + "," +
             csv_number(opt) + "," + csv_number(a.final_mean.mean) + "," + csv_number(a.final_mean.ci_lo) + "," +
             csv_number(a.final_mean.ci_hi) + "," + csv_number(percent_of_optimal(s.yardstick, a.final_mean.mean)) +
             "," + csv_number(a.final_mean.iqm) + "," + csv_number(a.greedy_mean.mean) + "," +
             csv_number(a.greedy_mean.ci_lo) + "," + csv_number(a.greedy_mean.ci_hi) + "," +
             csv_number(percent_of_optimal(s.yardstick, a.greedy_mean.mean)) + "," +
             csv_number(a.episodes_to_threshold.mean) + "," + csv_number(a.episodes_to_threshold.ci_lo) + "," +
             csv_number(a.episodes_to_threshold.ci_hi) + "," + std::to_string(a.reached) + "," +
             csv_number(a.switch_dip.mean) + "," + csv_number(a.switch_dip.ci_lo) + "," +
             csv_number(a.switch_dip.ci_hi) + "," + csv_number(a.train_seconds.mean) + "\n";
    }
  }
  return out;
}

std::string performance_profile_svg(const ScenarioResult& s) {
  LineChart chart;
  chart.frame.title = "Performance profile: " + s.name;
  chart.frame.x_label = s.yardstick.known ? "final mean return, % of optimal" : "final mean return";
  chart.frame.y_label = "fraction of runs reaching it";
  for (const AgentSummary& a : s.report.agents) {
    LineSeries line;
    line.label = a.label;
    line.colour = a.colour;
    std::vector<double> scores;
    for (double v : a.final_mean.values) scores.push_back(s.yardstick.known ? percent_of_optimal(s.yardstick, v) : v);
    if (scores.empty()) continue;
    // A step curve sampled finely: 0..100% of optimal in 0.5% steps (or
    // the returns' own range).
    double lo = 0.0, hi = 100.0;
    if (!s.yardstick.known) {
      lo = scores[0];
      hi = scores[0];
      for (double v : scores) {
        lo = std::fmin(lo, v);
        hi = std::fmax(hi, v);
      }
    }
    for (int k = 0; k <= 200; ++k) {
      const double x = lo + (hi - lo) * k / 200.0;
      std::size_t reach = 0;
      for (double v : scores) reach += v >= x ? 1 : 0;
      line.x.push_back(x);
      line.y.push_back(static_cast<double>(reach) / static_cast<double>(scores.size()));
    }
    chart.series.push_back(line);
  }
  return render_line_chart(chart);
}

std::string study_html(const StudyContents& study, const std::vector<std::string>& profile_svgs) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>nasdqn study</title>\n"
      "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
      "th{background:#f4f4f4}</style></head><body>\n<h1>Study report</h1>\n";
  for (std::size_t k = 0; k < study.scenarios.size(); ++k) {
    const ScenarioResult& s = study.scenarios[k];
    out += "<h2>Scenario " + html_escape(s.name) + "</h2>\n<p>" + html_escape(yardstick_line(s)) + ".</p>\n";
    out += as_html(headline(s));
    if (k < profile_svgs.size()) out += "<figure>" + profile_svgs[k] + "<figcaption>" + html_escape(kProfileNote) + "</figcaption></figure>\n";
    out += "<h3>Which agent beats which</h3>\n" + as_html(pairs_table(s));
    out += "<h3>The paper's claims, per transfer mode</h3>\n" + as_html(claims_table(s));
    out += "<details><summary>The rules behind the verdicts</summary><ul>\n";
    if (!s.claim_sets.empty()) {
      for (const ClaimResult& c : s.claim_sets[0].claims) out += "<li>(" + html_escape(c.id) + ") " + html_escape(c.rule) + "</li>\n";
    }
    out += "</ul></details>\n<p>The scenario's full report: <a href=\"" + html_escape(s.name) + "/report.html\">" +
           html_escape(s.name) + "/report.html</a>.</p>\n";
  }
  return out + "</body></html>\n";
}

bool build_study_report(const std::string& dir, const std::vector<std::string>& scenarios, std::string* error) {
  StudyContents study;
  if (!assemble_study(dir, scenarios, ReportOptions{}, &study, error)) return false;
  if (!nasdqn_host::make_dirs(dir + "/figures", error)) return false;
  std::vector<std::string> profiles;
  for (const ScenarioResult& s : study.scenarios) {
    profiles.push_back(performance_profile_svg(s));
    if (!nasdqn_host::write_file_atomic(dir + "/figures/performance_profile_" + s.name + ".svg", profiles.back(),
                                        error)) {
      return false;
    }
  }
  return nasdqn_host::write_file_atomic(dir + "/study.md", study_markdown(study), error) &&
         nasdqn_host::write_file_atomic(dir + "/study.csv", study_csv(study), error) &&
         nasdqn_host::write_file_atomic(dir + "/study.html", study_html(study, profiles), error);
}

}  // namespace nasdqn_app
