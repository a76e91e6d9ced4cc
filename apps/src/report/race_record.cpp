#include "report/race_record.h"

#include <cmath>

#include "nasdqn/deploy.h"

namespace nasdqn_app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// More than any run keeps (grow's ladder, a race's K + 1).
constexpr std::size_t kMaxKept = 16;

int best_by(const KeptNetworks& kept, double (*value)(const KeptNetwork&)) {
  int best = -1;
  for (std::size_t k = 0; k < kept.networks.size(); ++k) {
    const double v = value(kept.networks[k]);
    if (!std::isfinite(v)) continue;
    // Smallest first, so a strict > keeps the smaller on a tie.
    if (best < 0 || v > value(kept.networks[static_cast<std::size_t>(best)])) best = static_cast<int>(k);
  }
  return best;
}

}  // namespace

RaceRunStats race_run_stats(const std::vector<RaceCheckRow>& rows) {
  RaceRunStats s;
  s.present = !rows.empty();
  s.checks = rows.size();
  double gap_sum = 0.0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const RaceCheckRow& row = rows[r];
    if (row.chosen != row.incumbent) ++s.promotions;
    // The first evaluation compares networks none of which has acted for
    // long (the incumbent acted from scratch, the others watched): it says
    // little about acting against watching and is left out.
    if (r == 0) continue;
    double incumbent = kNaN, challenger = kNaN;
    for (std::size_t k = 0; k < row.candidates.size() && k < row.evals.size(); ++k) {
      if (row.candidates[k] == row.incumbent) {
        incumbent = row.evals[k];
      } else if (!(row.evals[k] <= challenger)) {
        challenger = row.evals[k];
      }
    }
    if (!std::isfinite(incumbent) || !std::isfinite(challenger)) continue;
    gap_sum += incumbent - challenger;
    ++s.gap_checks;
  }
  if (s.gap_checks > 0) s.tandem_gap = gap_sum / static_cast<double>(s.gap_checks);
  return s;
}

int kept_index_of(const KeptNetworks& kept, const std::string& arch) {
  for (std::size_t k = 0; k < kept.networks.size(); ++k) {
    if (kept.networks[k].arch == arch) return static_cast<int>(k);
  }
  return -1;
}

int kept_best_on_report(const KeptNetworks& kept) {
  return best_by(kept, [](const KeptNetwork& n) { return n.greedy_mean; });
}

int kept_smallest_within(const KeptNetworks& kept, double x_percent) {
  // The library's own rule on the recorded floats (run.json writes them
  // with 9 significant digits, so they read back exactly), as `nasdqn
  // export --smallest-within` applies it.
  if (kept.networks.empty() || kept.networks.size() > kMaxKept || !std::isfinite(kept.random_return)) return -1;
  float evals[kMaxKept] = {};
  bool present[kMaxKept] = {};
  for (std::size_t k = 0; k < kept.networks.size(); ++k) {
    evals[k] = static_cast<float>(kept.networks[k].train_eval);
    present[k] = std::isfinite(kept.networks[k].train_eval);
  }
  nasdqn::DeployConfig d;
  d.smallest_within = static_cast<float>(x_percent);
  return nasdqn::deploy_pick(d, evals, present, static_cast<int>(kept.networks.size()),
                             static_cast<float>(kept.random_return));
}

double cost_weight_rule(const KeptNetworks& kept, double share) {
  const int best = best_by(kept, [](const KeptNetwork& n) { return n.train_eval; });
  if (best < 0 || !std::isfinite(kept.random_return)) return kNaN;
  const KeptNetwork& b = kept.networks[static_cast<std::size_t>(best)];
  const double gap = b.train_eval - kept.random_return;
  if (!(gap > 0.0) || !(b.macs > 0.0)) return 0.0;
  return share * gap / (b.macs / 1000.0);
}

int kept_cost_weighted(const KeptNetworks& kept, double cost_weight) {
  int best = -1;
  double best_score = 0.0;
  for (std::size_t k = 0; k < kept.networks.size(); ++k) {
    const double score = kept.networks[k].train_eval - cost_weight * kept.networks[k].macs / 1000.0;
    if (!std::isfinite(score)) continue;
    if (best < 0 || score > best_score) {
      best = static_cast<int>(k);
      best_score = score;
    }
  }
  return best;
}

}  // namespace nasdqn_app
