#include "report/report_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nasdqn/search_space.h"
#include "report/cost_plane.h"
#include "report/report_agents.h"
#include "report/report_format.h"
#include "svg/svg_plot.h"
#include "svg/svg_strip.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// More points than pixels only makes the file bigger.
constexpr std::size_t kMaxCurvePoints = 800;

// The activation colours of the architecture timelines; not agent colours,
// since one timeline shows one run.
const char* const kReluColour = "#0072B2";
const char* const kTanhColour = "#E69F00";
const char* const kLreluColour = "#009E73";
const char* const kUnknownColour = "#999999";
const char* const kNeutral = "#888888";

// "Fixed medium (3x64)" on two lines under a category slot.
std::string axis_label(const std::string& label) {
  const std::size_t at = label.find(" (");
  if (at == std::string::npos) return label;
  return label.substr(0, at) + "\n" + label.substr(at + 1);
}

std::vector<const RunData*> runs_of(const ReportContents& r, const std::string& agent) {
  std::vector<const RunData*> out;
  for (const RunData& run : r.runs) {
    if (run.agent == agent && !run.returns.empty()) out.push_back(&run);
  }
  return out;
}

Figure learning_curves(const ReportContents& r) {
  const MetricsConfig& mc = r.options.metrics;
  LineChart chart;
  chart.frame.width = 900.0;
  chart.frame.height = 480.0;
  chart.frame.title = "Learning curves (" + std::to_string(mc.rolling_window) + "-episode rolling mean return)";
  chart.frame.x_label = "episode";
  chart.frame.y_label = "return per episode, rolling mean";
  chart.band_legend = "min to max over seeds";
  chart.references.push_back({mc.threshold, "threshold " + fmt_num(mc.threshold)});
  for (const AgentSummary& a : r.agents) {
    const std::vector<const RunData*> runs = runs_of(r, a.agent);
    if (runs.empty()) continue;
    std::vector<std::vector<double>> curves;
    std::size_t longest = 0;
    for (const RunData* run : runs) {
      curves.push_back(rolling_mean(run->returns, mc.rolling_window));
      longest = std::max(longest, run->returns.size());
    }
    const std::size_t stride = (longest + kMaxCurvePoints - 1) / kMaxCurvePoints;
    LineSeries s;
    s.label = a.label + (runs.size() > 1 ? " (" + std::to_string(runs.size()) + " seeds)" : " (1 seed)");
    s.colour = a.colour;
    for (std::size_t e = 0; e < longest; ++e) {
      if (e % stride != 0 && e + 1 != longest) continue;
      // Seeds that ran this far: a shorter run leaves the average here.
      double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
      std::size_t n = 0;
      for (const auto& c : curves) {
        if (e >= c.size() || !std::isfinite(c[e])) continue;
        sum += c[e];
        lo = std::min(lo, c[e]);
        hi = std::max(hi, c[e]);
        ++n;
      }
      s.x.push_back(static_cast<double>(e + 1));
      s.y.push_back(n > 0 ? sum / static_cast<double>(n) : kNaN);
      s.band_lo.push_back(n > 0 ? lo : kNaN);
      s.band_hi.push_back(n > 0 ? hi : kNaN);
    }
    chart.series.push_back(std::move(s));
  }
  return {"learning_curves.svg",
          "Mean over seeds of each agent's " + std::to_string(mc.rolling_window) +
              "-episode rolling mean return (the first episodes average what has been seen so far); the band spans "
              "the seeds' minimum to maximum; dashed: the threshold of the sample-efficiency metric.",
          render_line_chart(chart)};
}

Figure final_performance(const ReportContents& r) {
  const std::string w = std::to_string(r.options.metrics.final_window);
  BoxChart chart;
  chart.frame.title = "Final performance (mean return, last " + w + " episodes)";
  chart.frame.x_label = "agent";
  chart.frame.y_label = "mean return, last " + w + " episodes";
  chart.frame.margin_bottom = 70.0;
  for (const AgentSummary& a : r.agents) {
    chart.groups.push_back({axis_label(a.label), a.colour, a.final_mean.values});
  }
  return {"final_performance.svg",
          "final_mean per run (one point per seed) with the box spanning the quartiles, the thick line at the median "
          "and the whiskers at the minimum and maximum.",
          render_box_chart(chart)};
}

// One bar per agent in its colour, mean +- sample std across runs.
BarChart agent_bars(const ReportContents& r, MetricSummary AgentSummary::*metric, const std::string& legend) {
  BarChart chart;
  chart.frame.width = 900.0;
  chart.frame.margin_bottom = 70.0;
  chart.frame.x_label = "agent";
  BarSeries s;
  s.label = legend;
  s.colour = kNeutral;
  for (const AgentSummary& a : r.agents) {
    const MetricSummary& m = a.*metric;
    chart.categories.push_back(axis_label(a.label));
    s.values.push_back(m.n > 0 ? m.mean : kNaN);
    s.errors.push_back(m.std);
    s.category_colours.push_back(a.colour);
  }
  chart.series.push_back(s);
  return chart;
}

Figure episodes_to_threshold_figure(const ReportContents& r) {
  const MetricsConfig& mc = r.options.metrics;
  BarChart chart = agent_bars(r, &AgentSummary::episodes_to_threshold, "mean \u00b1 std, runs that reached");
  chart.frame.title = "Sample efficiency: episodes to threshold";
  chart.frame.y_label = "episodes until " + std::to_string(mc.rolling_window) + "-ep. mean > " + fmt_num(mc.threshold);
  for (const AgentSummary& a : r.agents) {
    // Narrow enough for five agents side by side.
    chart.notes.push_back(a.reached == 0 ? "none of " + std::to_string(a.runs_with_episodes) + "\nreached"
                                         : std::to_string(a.reached) + "/" + std::to_string(a.runs_with_episodes) +
                                               "\nreached");
  }
  return {"episodes_to_threshold.svg",
          "First episode at which the " + std::to_string(mc.rolling_window) + "-episode rolling mean return exceeds " +
              fmt_num(mc.threshold) + ": mean over the runs that reached it, error bar = sample std across them; the "
              "note says how many runs reached it.",
          render_bar_chart(chart)};
}

Figure stability(const ReportContents& r) {
  const std::string w = std::to_string(r.options.metrics.final_window);
  BarChart chart = agent_bars(r, &AgentSummary::final_std, "mean \u00b1 std across runs");
  chart.frame.title = "Stability: std of returns, last " + w + " episodes";
  chart.frame.y_label = "std of return, last " + w + " episodes";
  for (const AgentSummary& a : r.agents) chart.notes.push_back("n = " + std::to_string(a.final_std.n));
  return {"stability.svg",
          "final_std (population std of one run's returns over its last " + w +
              " episodes; lower = more stable), mean across runs with the sample std as error bar.",
          render_bar_chart(chart)};
}

Figure compute_cost(const ReportContents& r) {
  BarChart chart = agent_bars(r, &AgentSummary::train_seconds, "mean \u00b1 std across runs");
  chart.frame.title = "Compute cost: training wall time";
  chart.frame.y_label = "training time (s)";
  for (const AgentSummary& a : r.agents) {
    if (a.switch_seconds.n > 0 && a.switch_seconds.mean > 0.0) {
      chart.notes.push_back("switching\n" + fmt_num(a.switch_seconds.mean) + " s\n(" +
                            fmt_percent(a.switch_fraction.mean) + ")");
    } else {
      chart.notes.push_back(a.train_seconds.n == 0 ? "no run.json" : "");
    }
  }
  return {"compute_cost.svg",
          "train_seconds from each run's run.json (mean, error bar = sample std across runs); the note gives the mean "
          "time spent building, transferring and pruning on architecture switches and its share of training time.",
          render_bar_chart(chart)};
}

Figure architecture_frequency(const ReportContents& r) {
  const std::vector<std::string> names = paper_arch_names();
  BarChart chart;
  chart.frame.width = 1000.0;
  chart.frame.height = 520.0;
  chart.frame.margin_bottom = 118.0;
  chart.frame.title = "Architecture frequency (all seeds pooled)";
  chart.frame.x_label = "configuration (layers x units - activation)";
  chart.frame.y_label = "fraction of episodes";
  chart.rotate_labels = true;
  chart.categories = names;
  for (const AgentSummary& agent : r.agents) {
    if (!agent_changes_architecture(agent.agent)) continue;
    const AgentSummary* a = &agent;
    std::vector<std::size_t> counts(names.size(), 0);
    std::size_t total = 0;
    for (const RunData* run : runs_of(r, a->agent)) {
      const std::vector<std::size_t> c = count_names(run->arch, names);
      for (std::size_t k = 0; k < c.size(); ++k) counts[k] += c[k];
      total += run->arch.size();
    }
    if (total == 0) continue;
    BarSeries s;
    s.label = a->label;
    s.colour = a->colour;
    for (const std::size_t c : counts) {
      s.values.push_back(total > 0 ? static_cast<double>(c) / static_cast<double>(total) : kNaN);
    }
    chart.series.push_back(s);
  }
  return {"architecture_frequency.svg",
          "Fraction of all training episodes (every seed pooled) spent in each of the 27 configurations of the "
          "paper's search space, the searching agents (NAS-DQN, Random-NAS and their variants) side by side.",
          render_bar_chart(chart)};
}

// Every counted switch's dip, per agent that has one, with the table's
// mean dip and its CI: the table averages per-run means, so the bar is that
// number, not the mean of the points when runs have different counts.
Figure switch_dip(const ReportContents& r) {
  const SwitchCostConfig& c = r.options.metrics.switch_cost;
  const std::string w = std::to_string(c.window);
  StripChart chart;
  chart.frame.width = 900.0;
  chart.frame.margin_bottom = 86.0;  // three-line labels
  chart.frame.title = "Cost of a switch: return after minus before (" + w + " episodes each side)";
  chart.frame.x_label = "agent";
  chart.frame.y_label = "dip = mean after - mean before";
  chart.point_legend = "one point per switch";
  chart.mean_legend = "mean over runs of run means";
  chart.interval_legend = fmt_percent(r.options.bootstrap.confidence) + " CI of that mean";
  chart.zero_line = true;
  chart.empty_text = "no switch with " + w + " episodes on both sides";
  for (const AgentSummary& a : r.agents) {
    if (a.switch_dips.empty()) continue;
    const std::size_t n = a.switch_dips.size();
    chart.groups.push_back({axis_label(a.label) + "\n(" + std::to_string(n) + (n == 1 ? " switch)" : " switches)"),
                            a.colour, a.switch_dips, a.switch_dip.mean, a.switch_dip.ci_lo, a.switch_dip.ci_hi});
  }
  return {"switch_dip.svg",
          "dip = mean return of the " + w + " episodes after an architecture switch minus that of the " + w +
              " before it, one point per counted switch (every seed); the bar is the agent's mean over runs of each "
              "run's mean dip, the line beside it its bootstrap CI (with 2 or more runs). Agents without counted "
              "switches are left out.",
          render_strip_chart(chart)};
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::string t(suffix);
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

const char* activation_colour(const std::string& arch) {
  if (ends_with(arch, "-lrelu")) return kLreluColour;
  if (ends_with(arch, "-relu")) return kReluColour;
  if (ends_with(arch, "-tanh")) return kTanhColour;
  return kUnknownColour;
}

Figure architecture_over_time(const RunData& run, const std::string& label) {
  TimelineChart chart;
  chart.frame.width = 900.0;
  chart.frame.height = 640.0;
  chart.frame.margin_left = 112.0;
  chart.frame.title = "Architecture over time: " + label + ", seed " + std::to_string(run.seed);
  chart.frame.x_label = "episode";
  chart.frame.y_label = "configuration";
  chart.rows = paper_arch_names();
  // A configuration outside the paper's space still gets a row of its own.
  for (const std::string& a : run.arch) {
    if (!a.empty() && std::find(chart.rows.begin(), chart.rows.end(), a) == chart.rows.end()) chart.rows.push_back(a);
  }
  std::size_t start = 0;
  for (std::size_t e = 1; e <= run.arch.size(); ++e) {
    if (e < run.arch.size() && run.arch[e] == run.arch[start]) continue;
    const auto row = static_cast<std::size_t>(
        std::find(chart.rows.begin(), chart.rows.end(), run.arch[start]) - chart.rows.begin());
    if (!run.arch[start].empty()) {
      chart.spans.push_back({row, static_cast<double>(start) + 0.5, static_cast<double>(e) + 0.5,
                             activation_colour(run.arch[start])});
    }
    start = e;
  }
  for (const DecisionRow& d : run.decisions) chart.markers.push_back(static_cast<double>(d.episode) + 0.5);
  chart.x_lo = 0.5;
  chart.x_hi = static_cast<double>(run.arch.size()) + 0.5;
  chart.legend = {{"ReLU", kReluColour, LegendMark::kSwatch},
                  {"tanh", kTanhColour, LegendMark::kSwatch},
                  {"Leaky ReLU", kLreluColour, LegendMark::kSwatch}};
  if (!run.decisions.empty()) chart.legend.push_back({"architecture update", kNeutral, LegendMark::kDashedLine});
  return {"architecture_over_time_" + run.agent + "-seed" + std::to_string(run.seed) + ".svg",
          "Configuration trained in each episode of " + label + " seed " + std::to_string(run.seed) +
              (run.decisions.empty() ? "." : "; dashed lines mark the architecture updates (decisions file)."),
          render_timeline_chart(chart)};
}

}  // namespace

std::vector<std::string> paper_arch_names() {
  const nasdqn::SearchSpace space = nasdqn::paper_search_space();
  std::vector<std::string> names;
  for (std::size_t k = 0; k < space.size; ++k) {
    char buf[24];
    nasdqn::arch_name(space.configs[k], buf, sizeof buf);
    names.emplace_back(buf);
  }
  return names;
}

std::vector<Figure> build_figures(const ReportContents& report) {
  // The learning curves and the architecture frequency are drawn from the
  // run files; a report of summaries alone has none and leaves both out
  // rather than draw empty axes (a folder's earlier ones stay as they were).
  const bool run_files = !report.runs.empty();
  std::vector<Figure> figures;
  if (run_files) figures.push_back(learning_curves(report));
  figures.push_back(final_performance(report));
  figures.push_back(episodes_to_threshold_figure(report));
  figures.push_back(stability(report));
  figures.push_back(compute_cost(report));
  if (run_files) figures.push_back(architecture_frequency(report));
  figures.push_back(switch_dip(report));
  // The run report solves no DP for its pendulum's optimum, so the plane
  // shows the return itself (the study's shows % of optimal).
  const CostPlane plane = cost_plane_of(report, Yardstick{});
  figures.push_back({"cost_plane.svg", cost_plane_caption(plane),
                     cost_plane_svg(plane, "Return against cost per action of the deployed policy")});
  for (const RunData& run : report.runs) {
    if (agent_changes_architecture(run.agent) && !run.arch.empty()) {
      const AgentSummary* a = find_agent(report.agents, run.agent);
      figures.push_back(architecture_over_time(run, a != nullptr ? a->label : run.agent));
    }
  }
  return figures;
}

}  // namespace nasdqn_app
