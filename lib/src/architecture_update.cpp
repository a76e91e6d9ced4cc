#include "architecture_update.h"

#include "agent_table.h"
#include "distill.h"
#include "params_copy.h"
#include "sink_notify.h"

namespace nasdqn {

ProbeSet trainer_probes(const Trainer& t) {
  ProbeSet p;
  p.x = t.probe_x;
  p.count = t.config.probe_states;
  p.q_teacher = t.probe_q_old;
  p.q_student = t.probe_q_new;
  p.scratch_a = t.probe_scratch_a;
  p.scratch_b = t.probe_scratch_b;
  return p;
}

void install_networks(Trainer& t, std::uint8_t slot, const MlpView& online, const MlpView& target) {
  t.active_slot = slot;
  t.online = online;
  t.target = target;
  adam_moments_reset(t.adam, param_count(online.arch));
}

DistillMemory trainer_distill_memory(const Trainer& t) {
  DistillMemory mem;
  mem.adam_m = t.distill_m;
  mem.adam_v = t.distill_v;
  mem.plant = &t.config.plant;
  mem.box.theta = t.config.probe_theta;
  mem.box.omega = t.config.probe_omega;
  return mem;
}

namespace {

void record_fit_before(const ProbeFit& f, DecisionRecord& rec) {
  rec.q_drift_max = f.max_abs;
  rec.q_drift_mean = f.mean_abs;
  rec.q_drift_rel_rmse = f.rel_rmse;
  rec.greedy_agreement = f.agreement;
}

void record_fit_after(const ProbeFit& f, DecisionRecord& rec) {
  rec.q_drift_max_after = f.max_abs;
  rec.q_drift_mean_after = f.mean_abs;
  rec.q_drift_rel_rmse_after = f.rel_rmse;
  rec.greedy_agreement_after = f.agreement;
}

// Lines 24-28 of Algorithm 1: build Q' and Q'- in the idle pool slot,
// transfer (and distil, per config.transfer), copy to the target, swap
// references, prune D. Returns false when the guard refuses the switch: the
// old networks and the whole replay memory stay as they were.
bool switch_architecture(Trainer& t, std::uint16_t new_index, DecisionRecord& rec) {
  const TransferConfig& tc = t.config.transfer;
  const std::uint8_t slot = static_cast<std::uint8_t>(1u - t.active_slot);
  const MlpView new_online{t.space.configs[new_index], t.slot_params[slot][0]};
  const MlpView new_target{t.space.configs[new_index], t.slot_params[slot][1]};
  // Q'- is not drawn from the init stream: line 25 overwrites it with Q'.
  mlp_init(new_online, t.init_rng);
  if (transfer_preserves(tc.mode)) {
    rec.transfer_exact = transfer_weights_preserve(t.online, new_online);
  } else {
    transfer_weights(t.online, new_online);
    rec.transfer_exact = false;
  }
  const ProbeSet probes = trainer_probes(t);
  mlp_forward(t.online, probes.x, probes.count, t.probe_scratch_a, t.probe_scratch_b, t.probe_q_old);
  const ProbeFit before = measure_probe_fit(new_online, probes);
  record_fit_before(before, rec);
  ProbeFit after = before;
  // D is never empty here (every episode pushes), but distillation must not
  // sample an empty ring even if a caller configures one oddly.
  if (transfer_distills(tc.mode) && t.replay.size > 0u) {
    const DistillResult d = distill(tc, t.online, new_online, t.replay, t.config.dqn.batch_size,
                                    t.distill_rng, t.work, trainer_distill_memory(t), probes, before);
    rec.distill_steps = d.steps;
    after = d.fit;
  }
  record_fit_after(after, rec);
  if (tc.guard && !(after.rel_rmse <= tc.guard_max_relative_drift)) {
    rec.refused = true;
    return false;
  }
  copy_params(new_online.params, new_target.params, param_count(new_online.arch));
  install_networks(t, slot, new_online, new_target);
  replay_keep_newest(t.replay, t.config.prune_keep_fraction);
  rec.replay_after = t.replay.size;
  t.switches += 1u;
  return true;
}

}  // namespace

bool search_update(Trainer& t, DecisionRecord& rec, bool update_score) {
  // Line 21: UpdateScore, skipped for Random-NAS.
  if (update_score) {
    controller_update_score(t.controller, t.current, rec.interval_score);
    rec.score_updated = true;
  }
  // Line 22: c_new = SampleArchitecture().
  const std::uint16_t c_new = controller_sample(t.controller, t.controller_rng, &rec.sample);
  rec.epsilon_after = t.controller.epsilon;
  // Lines 23-29: switch when the configuration changes (unless the guard
  // refuses it: then c_current stays).
  rec.replay_before = t.replay.size;
  rec.replay_after = t.replay.size;
  t.deploy_previous = false;
  if (c_new != t.current && switch_architecture(t, c_new, rec)) {
    rec.switched = true;
    // Algorithm 1 updates after the final episode too; the network trained
    // in the last interval stays in the idle slot for deployment.
    if (trainer_finished(t)) {
      t.deploy_previous = true;
      t.previous_index = t.current;
    }
    // Line 30: c_current = c_new.
    t.current = c_new;
  }
  return rec.switched;
}

bool update_architecture(Trainer& t, const TrainerSink* sink) {
  // The sink's bracket covers all of it (controller, build, transfer,
  // distillation, prune) so a host can time what an update costs.
  notify_update_begin(sink);
  t.arch_updates += 1u;
  DecisionRecord rec;
  rec.update = t.arch_updates;
  rec.episode = t.episodes_done;
  rec.previous_index = t.current;
  rec.interval_episodes = t.interval_episodes;
  rec.transfer_mode = t.config.transfer.mode;
  // Line 20: S(c_current) = mean(R_interval).
  rec.interval_score = t.interval_return_sum / static_cast<float>(t.interval_episodes);
  // Lines 21-30, or the agent's own check instead (agent_table.h).
  rec.switched = agent_ops(t.config.agent).update(t, rec);
  // Line 31: reset the interval.
  t.interval_return_sum = 0.0f;
  t.interval_episodes = 0;
  notify_update_end(sink);
  notify_decision(sink, rec);
  return rec.switched;
}

}  // namespace nasdqn
