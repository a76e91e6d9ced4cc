#include "run/switch_summary.h"

#include <cmath>
#include <cstdio>

#include "nasdqn/agents.h"
#include "report/switch_cost.h"

namespace nasdqn_app {
namespace {

std::string num(double v, const char* format) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The counted switch at `episode`, if the switch-cost rules count it.
const SwitchCost* cost_at(const RunSwitchCost& costs, unsigned episode) {
  for (const SwitchCost& c : costs.switches) {
    if (c.episode == episode) return &c;
  }
  return nullptr;
}

}  // namespace

std::string switch_summary_text(const RunData& run) {
  if (!run.has_decisions) return "";
  const RunSwitchCost costs = run_switch_cost(run.returns, run.decisions);
  std::string out;
  // A race's switch is a promotion: the promoted network keeps its weights,
  // and the row's transfer columns describe the nominees' restarts instead.
  const nasdqn::AgentPreset* preset = nasdqn::agent_preset_find(run.agent.c_str());
  const bool race = preset != nullptr && preset->kind == nasdqn::AgentKind::kRace;
  for (const DecisionRow& d : run.decisions) {
    if (!d.switched && !d.refused) continue;
    out += "  episode " + std::to_string(d.episode) + ": " + d.previous + " -> " + d.chosen;
    if (race) {
      out += " (promoted on the common evaluation, no transfer)";
    } else {
      out += " (" + d.transfer_mode + (d.transfer_exact ? ", exact" : ", inexact") + "): relative Q drift " +
             num(d.q_drift_rel_rmse, "%.4f") + " -> " + num(d.q_drift_rel_rmse_after, "%.4f") + " after " +
             std::to_string(d.distill_steps) + " distillation steps, greedy agreement " +
             num(d.greedy_agreement, "%.3f") + " -> " + num(d.greedy_agreement_after, "%.3f");
    }
    if (d.refused) {
      out += "; refused by the guard\n";
      continue;
    }
    const SwitchCost* c = cost_at(costs, d.episode);
    if (c == nullptr) {
      out += "; dip n/a (fewer than " + std::to_string(kSwitchWindow) + " episodes on a side)\n";
      continue;
    }
    out += "; return " + num(c->before, "%.1f") + " -> " + num(c->after, "%.1f") + " (dip " +
           num(c->dip, "%+.1f") + "), " +
           (c->recovery ? "back within 5% after " + std::to_string(*c->recovery) + " episodes" : "never back within 5%") +
           "\n";
  }
  if (out.empty()) out = "  no architecture switch\n";
  return out;
}

}  // namespace nasdqn_app
