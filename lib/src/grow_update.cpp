#include "grow_update.h"

#include "architecture_update.h"
#include "check_rollouts.h"
#include "checks.h"
#include "distill.h"
#include "params_copy.h"

namespace nasdqn {
namespace {

// Greedy rollouts of `net` from the check's start states, in order.
ReturnStats evaluate(Trainer& t, const MlpView& net) {
  return evaluate_from_starts(t, net, t.grow.eval_starts, t.config.grow.eval_episodes);
}

float scale_of(const GrowState& g) { return g.bound - g.random_return; }

// Builds the next rung in the idle pool slot: the online and the target
// network grow by the same exact transform (the new units start from the
// same fresh incoming weights in both), the sync schedule and the whole
// replay memory stay as they are, and epsilon-greedy explores again.
void grow_one_rung(Trainer& t, DecisionRecord& rec) {
  const std::uint16_t next = static_cast<std::uint16_t>(t.current + 1u);
  const std::uint8_t slot = static_cast<std::uint8_t>(1u - t.active_slot);
  const MlpView new_online{t.space.configs[next], t.slot_params[slot][0]};
  const MlpView new_target{t.space.configs[next], t.slot_params[slot][1]};
  mlp_init(new_online, t.init_rng);
  copy_params(new_online.params, new_target.params, param_count(new_online.arch));
  const bool online_exact = transfer_weights_preserve(t.online, new_online);
  const bool target_exact = transfer_weights_preserve(t.target, new_target);
  rec.transfer_exact = online_exact && target_exact;  // the ladder was validated exact
  const ProbeSet probes = trainer_probes(t);
  mlp_forward(t.online, probes.x, probes.count, t.probe_scratch_a, t.probe_scratch_b, t.probe_q_old);
  const ProbeFit fit = measure_probe_fit(new_online, probes);
  rec.q_drift_max = fit.max_abs;
  rec.q_drift_mean = fit.mean_abs;
  rec.q_drift_rel_rmse = fit.rel_rmse;
  rec.greedy_agreement = fit.agreement;
  rec.q_drift_max_after = fit.max_abs;
  rec.q_drift_mean_after = fit.mean_abs;
  rec.q_drift_rel_rmse_after = fit.rel_rmse;
  rec.greedy_agreement_after = fit.agreement;
  install_networks(t, slot, new_online, new_target);
  t.current = next;
  const float boost = t.config.grow.epsilon_on_growth;
  t.epsilon = t.epsilon > boost ? t.epsilon : boost;
  t.switches += 1u;
  t.grow.growths += 1u;
  t.grow.checks_on_rung = 0;
}

}  // namespace

void grow_start(Trainer& t) {
  GrowState& g = t.grow;
  g.random_return = draw_check_starts(t.config, t.config.grow.eval_episodes, g.eval_starts);
  // The best return an episode can have: the horizon at the plant's
  // largest reward per step (the pendulum's cos(theta) - lambda tau^2 <= 1).
  const PlantSpec plant = plant_spec(t.config.plant);
  g.bound = static_cast<float>(plant.horizon) * plant.reward_max;
}

bool grow_check(Trainer& t, DecisionRecord& rec) {
  GrowState& g = t.grow;
  const GrowConfig& cfg = t.config.grow;
  const std::uint16_t r = t.current;
  rec.grow_check = true;
  rec.transfer_mode = TransferMode::kPreserve;
  const ReturnStats stats = evaluate(t, t.online);
  const float e = stats.mean;
  rec.eval_mean = e;
  rec.eval_std = return_stats_std(stats);
  g.checks += 1u;
  g.checks_on_rung += 1u;
  // The rung's kept network: its best-evaluated one (a later one on ties:
  // it has trained longer). A non-finite evaluation is never kept.
  if (is_finite(e) && (!g.snapshot_kept[r] || e >= g.snapshot_eval[r])) {
    copy_params(t.online.params, g.snapshots[r], param_count(t.online.arch));
    g.snapshot_eval[r] = e;
    g.snapshot_kept[r] = true;
  }
  const float best = g.snapshot_kept[r] ? g.snapshot_eval[r] : e;
  rec.rung_best = best;
  constexpr std::uint32_t kRing = kMaxGrowPatience + 1u;
  g.best_history[(g.checks_on_rung - 1u) % kRing] = best;
  const float tolerance = cfg.plateau_tolerance * scale_of(g);
  rec.tolerance_return = tolerance;
  rec.headroom = g.bound - best;
  const bool enough = g.checks_on_rung > cfg.patience;
  if (enough) {
    rec.improvement = best - g.best_history[(g.checks_on_rung - 1u - cfg.patience) % kRing];
  }
  rec.plateau = enough && rec.improvement <= tolerance;
  rec.at_ceiling = rec.headroom <= tolerance;
  rec.helped = r == 0u || !g.snapshot_kept[r - 1u] || best > g.snapshot_eval[r - 1u] + tolerance;
  if (rec.plateau && !rec.helped && cfg.stop_when_unhelped) g.frozen = true;
  const bool room = r + 1u < t.space.size;
  if (rec.plateau && !g.frozen && !rec.at_ceiling && room && !trainer_finished(t)) {
    grow_one_rung(t, rec);
    rec.grew = true;
  }
  rec.frozen = g.frozen;
  return rec.grew;
}

int grow_deployed_rung(const Trainer& t) {
  return deploy_pick(t.config.deploy, t.grow.snapshot_eval, t.grow.snapshot_kept, t.space.size,
                     t.grow.random_return);
}

}  // namespace nasdqn
