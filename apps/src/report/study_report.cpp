#include "report/study_report.h"

#include <cmath>
#include <limits>

#include "report/cost_plane.h"
#include "report/race_tables.h"
#include "report/report_claims.h"
#include "report/report_format.h"
#include "report/report_html.h"
#include "report/report_tables.h"
#include "svg/svg_plot.h"

namespace nasdqn_app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string percent_ci(const Yardstick& y, const MetricSummary& m) {
  if (m.n == 0 || !y.known) return "n/a";
  return fmt_num(percent_of_optimal(y, m.mean)) + "% " +
         fmt_interval(percent_of_optimal(y, m.ci_lo), percent_of_optimal(y, m.ci_hi));
}

// The headline: one row per agent, each metric's mean over the seeds with
// its 95% bootstrap CI.
Table headline(const ScenarioResult& s) {
  Table t;
  t.header = {"agent", "runs", "final mean [95% CI]", "% of optimal", "greedy mean [95% CI]", "greedy % of optimal",
              "episodes to threshold [95% CI]", "reached", "post-switch dip [95% CI]", "train s [95% CI]"};
  for (const AgentSummary& a : s.report.agents) {
    t.rows.push_back({a.label, std::to_string(a.runs_with_episodes), mean_ci_text(a.final_mean),
                      percent_ci(s.yardstick, a.final_mean), mean_ci_text(a.greedy_mean),
                      percent_ci(s.yardstick, a.greedy_mean), mean_ci_text(a.episodes_to_threshold),
                      std::to_string(a.reached) + "/" + std::to_string(a.runs_with_episodes),
                      mean_ci_text(a.switch_dip), mean_ci_text(a.train_seconds)});
  }
  return t;
}

std::string iqm_text(const MetricSummary& m) { return m.n == 0 ? std::string("n/a") : fmt_num(m.iqm); }

// The same metrics as interquartile means over the seeds: robust to the
// one run in ten that collapses or shines (Agarwal et al. 2021).
Table iqm_table(const ScenarioResult& s) {
  Table t;
  t.header = {"agent", "final mean", "% of optimal", "greedy mean", "episodes to threshold", "post-switch dip",
              "train s"};
  for (const AgentSummary& a : s.report.agents) {
    const std::string pct = a.final_mean.n == 0 || !s.yardstick.known
                                ? std::string("n/a")
                                : fmt_num(percent_of_optimal(s.yardstick, a.final_mean.iqm)) + "%";
    t.rows.push_back({a.label, iqm_text(a.final_mean), pct, iqm_text(a.greedy_mean),
                      iqm_text(a.episodes_to_threshold), iqm_text(a.switch_dip), iqm_text(a.train_seconds)});
  }
  return t;
}

std::string prob_interval(double lo, double hi) {
  return std::isfinite(lo) && std::isfinite(hi) ? "[" + fmt_prob(lo) + ", " + fmt_prob(hi) + "]" : "n/a";
}

Table pairs_table(const ScenarioResult& s) {
  Table t;
  t.header = {"A", "B", "P(A's final mean > B's) [95% CI]", "runs", "P(A's greedy mean > B's) [95% CI]", "runs"};
  for (const PairComparison& p : s.pairs) {
    const bool greedy = p.greedy_runs_a > 0 && p.greedy_runs_b > 0;
    t.rows.push_back({p.a, p.b, fmt_prob(p.p) + " " + prob_interval(p.ci_lo, p.ci_hi),
                      std::to_string(p.runs_a) + " x " + std::to_string(p.runs_b),
                      greedy ? fmt_prob(p.p_greedy) + " " + prob_interval(p.greedy_ci_lo, p.greedy_ci_hi)
                             : std::string("n/a"),
                      std::to_string(p.greedy_runs_a) + " x " + std::to_string(p.greedy_runs_b)});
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
  const ReportOptions& o = s.report.options;
  const std::string whose = !o.gymnasium_id.empty() ? " (Gymnasium's reward threshold for " + o.gymnasium_id + ")"
                            : o.threshold_note.empty() ? " (the paper's)"
                            : s.yardstick.known        ? " (75% of optimal)"
                                                       : " (the plant's)";
  const std::string threshold = "; episodes to threshold: the first episode whose " +
                                std::to_string(o.metrics.rolling_window) + "-episode mean exceeds " +
                                fmt_num(o.metrics.threshold) + whose;
  if (!o.gymnasium_id.empty()) return "returns in the plant's own units (it has no DP optimum)" + threshold;
  if (!s.yardstick.known) return "optimal return unknown (no valid pendulum in config.json)" + threshold;
  return "optimal mean return " + fmt_num(s.yardstick.optimal) + ", zero torque " + fmt_num(s.yardstick.zero_torque) +
         ", uniformly random actions " + fmt_num(s.yardstick.random_action) +
         " (dynamic programming on the scenario's pendulum, as `nasdqn optimal`)" + threshold;
}

std::string as_markdown(const Table& t) { return md_table(t.header, t.rows); }
std::string as_html(const Table& t) { return html_table(t.header, t.rows); }

const char* const kPairsNote =
    "P(A beats B): the fraction of (run of A, run of B) pairs in which A's final mean (or the greedy mean of its "
    "deployed policy) is higher (ties count half); its 95% CI is a bootstrap that resamples the runs of A and of B "
    "independently.";

const char* const kNoPairs =
    "No pair to compare: the pairs are nas vs random, nas-fp vs random-fp, nas-fp vs nas, random-fp vs random, "
    "nas-fp vs each fixed network, nas vs medium, grow vs each fixed network and race vs random-race, and no pair "
    "has both its agents in this scenario.";

const char* const kProfileNote =
    "A performance profile: for each x, the fraction of the agent's runs whose final mean (last 100 "
    "episodes) reaches x; a curve further right and up is better everywhere (Agarwal et al. 2021).";

// The tables of race_tables.h that have rows, each with its note.
std::vector<std::pair<const char*, TextTable>> candidate_tables(const ScenarioResult& s) {
  std::vector<std::pair<const char*, TextTable>> out;
  for (auto& t : {std::make_pair(kRaceCourseNote, race_course_table(s.report)),
                  std::make_pair(kCheaperChoiceNote, cheaper_choice_table(s.report)),
                  std::make_pair(kParetoNote, pareto_table(s.report))}) {
    if (!t.second.rows.empty()) out.push_back(t);
  }
  return out;
}

}  // namespace

std::string study_markdown(const StudyContents& study) {
  std::string out = "# Study report\n\n";
  for (const ScenarioResult& s : study.scenarios) {
    out += "## Scenario `" + s.name + "`\n\n" + yardstick_line(s) + ".\n\n" + as_markdown(headline(s)) + "\n";
    out += "The same, as interquartile means (IQM) over the seeds:\n\n" + as_markdown(iqm_table(s)) + "\n";
    out += std::string(kCostTableNote) + "\n\n" + md_table(cost_table_header(), cost_table_rows(s.report)) + "\n";
    out += "Figure: `figures/cost_plane_" + s.name + ".svg`. " +
           cost_plane_caption(cost_plane_of(s.report, s.yardstick)) + "\n\n";
    out += std::string(kPairsNote) + "\n\n" +
           (s.pairs.empty() ? std::string(kNoPairs) + "\n" : as_markdown(pairs_table(s))) + "\n";
    for (const auto& t : candidate_tables(s)) {
      out += std::string(t.first) + "\n\n" + md_table(t.second.header, t.second.rows) + "\n";
    }
    out += "The paper's claims, per transfer mode:\n\n" + as_markdown(claims_table(s)) + "\n";
    out += "Figure: `figures/performance_profile_" + s.name + ".svg`. The scenario's full report: `" + s.name + "/" +
           s.full_report + "`.\n\n";
  }
  return out;
}

// Per metric: mean, CI bounds and IQM, so a reader can redo any table.
std::string study_csv(const StudyContents& study) {
  const char* const kMetrics[] = {"final", "greedy", "ett", "dip", "train_seconds"};
  std::string out = "scenario,agent,runs,optimal,threshold,reached";
  for (const char* m : kMetrics) {
    const std::string p = m;
    out += "," + p + "_mean," + p + "_ci_lo," + p + "_ci_hi," + p + "_iqm";
  }
  out += ",final_pct_optimal,greedy_pct_optimal,deployed_runs,deployed_macs_mean\n";
  for (const ScenarioResult& s : study.scenarios) {
    for (const AgentSummary& a : s.report.agents) {
      const double opt = s.yardstick.known ? s.yardstick.optimal : std::nan("");
      out += csv_field(s.name) + "," + csv_field(a.agent) + "," + std::to_string(a.runs_with_episodes) + "," +
             csv_number(opt) + "," + csv_number(s.report.options.metrics.threshold) + "," + std::to_string(a.reached);
      for (const MetricSummary* m :
           {&a.final_mean, &a.greedy_mean, &a.episodes_to_threshold, &a.switch_dip, &a.train_seconds}) {
        const double none = std::nan("");  // an agent without a value leaves all four empty
        const bool have = m->n > 0;
        out += "," + csv_number(have ? m->mean : none) + "," + csv_number(have ? m->ci_lo : none) + "," +
               csv_number(have ? m->ci_hi : none) + "," + csv_number(have ? m->iqm : none);
      }
      out += "," + csv_number(percent_of_optimal(s.yardstick, a.final_mean.mean)) + "," +
             csv_number(percent_of_optimal(s.yardstick, a.greedy_mean.mean)) + "," +
             std::to_string(a.deployed_macs.n) + "," +
             csv_number(a.deployed_macs.n > 0 ? a.deployed_macs.mean : std::nan("")) + "\n";
    }
  }
  return out;
}

std::string performance_profile_svg(const ScenarioResult& s) {
  LineChart chart;
  chart.frame.title = "Performance profile: " + s.name;
  chart.frame.x_label = s.yardstick.known ? "final mean return, % of optimal" : "final mean return";
  chart.frame.y_label = "fraction of runs reaching it";
  // Every agent's runs on one x range: 0..100% of optimal, widened to any
  // run below 0% (a swing-up run can end below zero) or above 100% (noise
  // in the DP's last digit); the runs' own range when the optimum is
  // unknown.
  std::vector<std::vector<double>> scores;
  double lo = s.yardstick.known ? 0.0 : kInf, hi = s.yardstick.known ? 100.0 : -kInf;
  for (const AgentSummary& a : s.report.agents) {
    scores.emplace_back();
    for (double v : a.final_mean.values) {
      const double x = s.yardstick.known ? percent_of_optimal(s.yardstick, v) : v;
      scores.back().push_back(x);
      lo = std::fmin(lo, x);
      hi = std::fmax(hi, x);
    }
  }
  for (std::size_t k = 0; k < s.report.agents.size(); ++k) {
    if (scores[k].empty()) continue;
    LineSeries line;
    line.label = s.report.agents[k].label;
    line.colour = s.report.agents[k].colour;
    // A step curve sampled at 201 points of the range.
    for (int step = 0; step <= 200; ++step) {
      const double x = lo + (hi - lo) * step / 200.0;
      std::size_t reach = 0;
      for (double v : scores[k]) reach += v >= x ? 1 : 0;
      line.x.push_back(x);
      line.y.push_back(static_cast<double>(reach) / static_cast<double>(scores[k].size()));
    }
    chart.series.push_back(line);
  }
  return render_line_chart(chart);
}

std::string cost_plane_svg(const ScenarioResult& s) {
  return cost_plane_svg(cost_plane_of(s.report, s.yardstick), "Return against cost per action: " + s.name);
}

std::string study_html(const StudyContents& study, const std::vector<std::string>& profile_svgs) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>nasdqn study</title>\n"
      "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}svg{max-width:100%;height:auto}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
      "th{background:#f4f4f4}</style></head><body>\n<h1>Study report</h1>\n";
  for (std::size_t k = 0; k < study.scenarios.size(); ++k) {
    const ScenarioResult& s = study.scenarios[k];
    out += "<h2>Scenario " + html_escape(s.name) + "</h2>\n<p>" + html_escape(yardstick_line(s)) + ".</p>\n";
    out += as_html(headline(s));
    out += "<p>The same, as interquartile means (IQM) over the seeds:</p>\n" + as_html(iqm_table(s));
    if (k < profile_svgs.size()) out += "<figure>" + profile_svgs[k] + "<figcaption>" + html_escape(kProfileNote) + "</figcaption></figure>\n";
    out += "<h3>Cost per action of the deployed policy</h3>\n<p>" + html_escape(kCostTableNote) + "</p>\n" +
           as_html(Table{cost_table_header(), cost_table_rows(s.report)});
    out += "<figure>" + cost_plane_svg(s) + "<figcaption>" +
           html_escape(cost_plane_caption(cost_plane_of(s.report, s.yardstick))) + "</figcaption></figure>\n";
    out += "<h3>Which agent beats which</h3>\n<p>" + html_escape(kPairsNote) + "</p>\n" +
           (s.pairs.empty() ? "<p>" + html_escape(kNoPairs) + "</p>\n" : as_html(pairs_table(s)));
    const auto candidates = candidate_tables(s);
    if (!candidates.empty()) out += "<h3>Choosing among candidates</h3>\n";
    for (const auto& t : candidates) {
      out += "<p>" + html_escape(t.first) + "</p>\n" + html_table(t.second.header, t.second.rows);
    }
    out += "<h3>The paper's claims, per transfer mode</h3>\n" + as_html(claims_table(s));
    out += "<details><summary>The rules behind the verdicts</summary><ul>\n";
    if (!s.claim_sets.empty()) {
      for (const ClaimResult& c : s.claim_sets[0].claims) out += "<li>(" + html_escape(c.id) + ") " + html_escape(c.rule) + "</li>\n";
    }
    const std::string link = html_escape(s.name + "/" + s.full_report);
    out += "</ul></details>\n<p>The scenario's full report: <a href=\"" + link + "\">" + link + "</a>.</p>\n";
  }
  return out + "</body></html>\n";
}

}  // namespace nasdqn_app
