#include "report/cost_plane.h"

#include <cmath>

#include "report/m4_act_cost.h"
#include "report/race_tables.h"
#include "report/report_format.h"
#include "common/stats.h"
#include "svg/svg_scatter.h"

namespace nasdqn_app {
namespace {

// The greedy means of the runs on the plane; where those are all of the
// agent's runs with a greedy mean, the headline's own summary, so the
// figure's interval is the one the tables print.
MetricSummary score_summary_of(const AgentSummary& a, const std::vector<double>& greedy,
                               const BootstrapConfig& bootstrap) {
  if (greedy.size() == a.greedy_mean.n) return a.greedy_mean;
  BootstrapConfig config = bootstrap;
  config.seed = bootstrap.seed ^ label_hash(a.agent + "/cost_plane_greedy_mean");
  return summarise_metric(greedy, config);
}

double scaled(const Yardstick& y, double v) { return y.known ? percent_of_optimal(y, v) : v; }

std::string joined_labels(const std::vector<std::string>& labels) {
  std::string out;
  for (const std::string& l : labels) out += (out.empty() ? "" : ", ") + l;
  return out;
}

std::string shapes_text(const AgentSummary& a) {
  std::string out;
  for (const auto& shape : a.deployed_shapes) {
    out += (out.empty() ? "" : ", ") + shape.first + " (" + std::to_string(shape.second) + ")";
  }
  return out.empty() ? std::string("not recorded") : out;
}

// The mean measured M4F instructions over the runs with a known network,
// when tools/act-cost measured every shape deployed.
std::string m4_text(const AgentSummary& a) {
  double sum = 0.0;
  double runs = 0.0;
  for (const auto& shape : a.deployed_shapes) {
    M4ActCost cost;
    if (!m4_act_cost_of(shape.first, &cost)) return "n/a";
    const double count = static_cast<double>(shape.second);
    sum += cost.instructions_o3 * count;
    runs += count;
  }
  return runs == 0.0 ? std::string("n/a") : fmt_num(sum / runs);
}

}  // namespace

const char* const kCostTableNote =
    "Cost per action of the deployed policy: the multiply-accumulates of one forward pass of its network "
    "(nasdqn::arch_macs, the same on every compiler and target), from each run's run.json; for the fixed "
    "networks it follows from the agent, and runs whose run.json does not name its network (written before "
    "it did) have none. M4F instructions: executed instructions of one policy_act on the Cortex-M4F at -O3 "
    "(arm-none-eabi-gcc 12.2.1, qemu-system-arm -icount, tools/act-cost), for the shapes it measures (the "
    "nine ReLU shapes); n/a when a deployed shape was not measured.";

CostPlane cost_plane_of(const ReportContents& report, const Yardstick& yardstick) {
  CostPlane plane;
  plane.percent = yardstick.known;
  for (const AgentSummary& a : report.agents) {
    CostPlaneAgent agent;
    agent.agent = a.agent;
    agent.label = a.label;
    agent.colour = a.colour;
    std::vector<double> greedy;
    double macs_sum = 0.0;
    for (const RunMetrics& m : report.run_metrics) {
      if (m.agent != a.agent || !(m.deployed_macs > 0.0) || !std::isfinite(m.greedy_mean)) continue;
      agent.macs.push_back(m.deployed_macs);
      agent.score.push_back(scaled(yardstick, m.greedy_mean));
      greedy.push_back(m.greedy_mean);
      macs_sum += m.deployed_macs;
    }
    if (agent.macs.empty()) {
      plane.left_out.push_back(a.label);
      continue;
    }
    agent.mean_macs = macs_sum / static_cast<double>(agent.macs.size());
    MetricSummary s = score_summary_of(a, greedy, report.options.bootstrap);
    s.mean = scaled(yardstick, s.mean);
    s.ci_lo = scaled(yardstick, s.ci_lo);
    s.ci_hi = scaled(yardstick, s.ci_hi);
    s.values = agent.score;
    agent.score_summary = s;
    plane.agents.push_back(agent);
  }
  for (const AgentSummary& a : report.agents) {
    const std::vector<ParetoShape> front = pareto_shapes(report, a.agent);
    if (front.empty()) continue;
    CostPlaneAgent p;
    p.agent = a.agent;
    p.label = a.label + ": Pareto set of the final candidates (a point per shape)";
    p.colour = a.colour;
    for (const ParetoShape& shape : front) {
      p.macs.push_back(shape.macs);
      p.score.push_back(scaled(yardstick, shape.mean_greedy));
    }
    plane.pareto.push_back(p);
  }
  return plane;
}

std::string cost_plane_svg(const CostPlane& plane, const std::string& title) {
  ScatterChart chart;
  chart.frame.width = 900.0;
  chart.frame.height = 500.0;
  chart.frame.title = title;
  chart.frame.x_label = "cost per action: multiply-accumulates of one forward pass (log scale)";
  chart.frame.y_label = plane.percent ? "greedy mean of the deployed policy, % of optimal"
                                      : "greedy mean return of the deployed policy";
  chart.marker_legend = "agent: mean cost, mean return";
  chart.interval_legend = "95% CI of the mean return";
  chart.empty_text = "no run with a known deployed network";
  if (plane.percent) chart.references.push_back({100.0, "optimal (100%)"});
  if (!plane.left_out.empty()) chart.note = "left out, deployed network unknown: " + joined_labels(plane.left_out);
  for (const CostPlaneAgent& a : plane.agents) {
    chart.groups.push_back({a.label, a.colour, a.macs, a.score, a.mean_macs, a.score_summary.mean,
                            a.score_summary.ci_lo, a.score_summary.ci_hi});
  }
  const double none = std::nan("");
  for (const CostPlaneAgent& p : plane.pareto) {
    chart.groups.push_back({p.label, p.colour, p.macs, p.score, none, none, none, none});
  }
  return render_scatter_chart(chart);
}

std::string cost_plane_caption(const CostPlane& plane) {
  std::string out = std::string("Cost per action of the deployed policy (multiply-accumulates per forward pass, log "
                                "scale) against its greedy mean") +
                    (plane.percent ? " as % of the scenario's optimal mean return" : " return") +
                    ": a light point per run, a marker per agent at the mean cost and the mean return of its runs, "
                    "the bar the 95% bootstrap CI of that return; the fixed networks are the reference at their "
                    "own cost.";
  if (!plane.pareto.empty()) {
    out += " For the agents that keep their candidates, the Pareto set of the final candidates too: a point per "
           "shape at its cost and the mean greedy return of the runs that ended with it.";
  }
  if (!plane.left_out.empty()) {
    out += " Left out, no run with a known deployed network and a greedy mean: " + joined_labels(plane.left_out) + ".";
  }
  return out;
}

std::vector<std::string> cost_table_header() {
  return {"agent", "runs with a known network", "MACs per action (mean over seeds)",
          "M4F instructions per action, -O3 (mean over seeds)", "deployed shapes (runs)"};
}

std::vector<std::vector<std::string>> cost_table_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (const AgentSummary& a : report.agents) {
    rows.push_back({a.label, std::to_string(a.deployed_macs.n) + " of " + std::to_string(a.seeds.size()),
                    a.deployed_macs.n == 0 ? std::string("n/a") : fmt_num(a.deployed_macs.mean), m4_text(a),
                    shapes_text(a)});
  }
  return rows;
}

}  // namespace nasdqn_app
