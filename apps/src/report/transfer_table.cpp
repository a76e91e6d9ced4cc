#include "report/transfer_table.h"

#include <cmath>

#include "report/report_format.h"

namespace nasdqn_app {
namespace {

// Mean of the finite values; NaN without any.
struct Mean {
  double sum = 0.0;
  std::size_t n = 0;
  void add(double v) {
    if (std::isfinite(v)) {
      sum += v;
      n += 1;
    }
  }
  double value() const { return n > 0 ? sum / static_cast<double>(n) : std::nan(""); }
};

}  // namespace

std::vector<std::string> transfer_table_header() {
  return {"agent",           "switches", "transfer modes",    "exact", "relative Q drift after transfer",
          "after distillation", "greedy agreement after transfer", "after distillation",
          "distillation steps (mean)", "refused"};
}

std::vector<std::vector<std::string>> transfer_table_rows(const ReportContents& report) {
  std::vector<std::vector<std::string>> rows;
  for (const AgentSummary& a : report.agents) {
    std::size_t switches = 0, exact = 0, refused = 0;
    std::vector<std::string> modes;
    Mean drift, drift_after, agree, agree_after, steps;
    for (const RunData& run : report.runs) {
      if (run.agent != a.agent) continue;
      for (const DecisionRow& d : run.decisions) {
        if (!d.switched && !d.refused) continue;
        switches += d.switched ? 1u : 0u;
        refused += d.refused ? 1u : 0u;
        exact += d.transfer_exact ? 1u : 0u;
        bool seen = false;
        for (const std::string& m : modes) seen = seen || m == d.transfer_mode;
        if (!seen) modes.push_back(d.transfer_mode);
        drift.add(d.q_drift_rel_rmse);
        drift_after.add(d.q_drift_rel_rmse_after);
        agree.add(d.greedy_agreement);
        agree_after.add(d.greedy_agreement_after);
        steps.add(static_cast<double>(d.distill_steps));
      }
    }
    if (switches + refused == 0) continue;
    std::string mode_list;
    for (const std::string& m : modes) mode_list += (mode_list.empty() ? "" : ", ") + m;
    rows.push_back({a.label, std::to_string(switches), mode_list, std::to_string(exact), fmt_num(drift.value()),
                    fmt_num(drift_after.value()), fmt_num(agree.value()), fmt_num(agree_after.value()),
                    fmt_num(steps.value()), std::to_string(refused)});
  }
  return rows;
}

}  // namespace nasdqn_app
