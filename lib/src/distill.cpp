#include "distill.h"

#include "adam.h"

#include "nasdqn/dmath.h"

namespace nasdqn {
namespace {

bool fit_reached(const TransferConfig& c, const ProbeFit& f) {
  return f.rel_rmse <= c.distill_tolerance && f.agreement >= c.distill_agreement;
}

// State k of the batch: from the probe box with probability
// distill_box_fraction (a fresh uniform draw, never a probe itself), else
// a uniform replay transition's state. One draw decides, then the state's
// own draws follow, all from `rng` in batch order.
void draw_state(const TransferConfig& c, const ReplayBuffer& replay, const DistillMemory& mem, Rng& rng,
                float* out) {
  if (c.distill_box_fraction > 0.0f && rng_uniform01(rng) < c.distill_box_fraction) {
    plant_synthetic_observation(*mem.plant, mem.box, rng, out);
    return;
  }
  const TransitionView t = replay_at(replay, replay_sample_index(replay, rng));
  for (std::uint32_t d = 0; d < replay.observation_size; ++d) out[d] = t.state[d];
}

}  // namespace

ProbeFit probe_fit(const float* q_teacher, const float* q_student, std::uint32_t probes, std::uint32_t actions) {
  ProbeFit f;
  float sum_abs = 0.0f, sum_sq = 0.0f, sum_ref = 0.0f;
  std::uint32_t agree = 0;
  for (std::uint32_t p = 0; p < probes; ++p) {
    const float* qt = q_teacher + p * actions;
    const float* qs = q_student + p * actions;
    for (std::uint32_t a = 0; a < actions; ++a) {
      const float d = qs[a] - qt[a];
      const float ad = d < 0.0f ? -d : d;
      f.max_abs = ad > f.max_abs ? ad : f.max_abs;
      sum_abs = sum_abs + ad;
      sum_sq = sum_sq + d * d;
      sum_ref = sum_ref + qt[a] * qt[a];
    }
    if (argmax_action(qt, actions) == argmax_action(qs, actions)) agree += 1u;
  }
  const float count = static_cast<float>(probes * actions);
  f.mean_abs = sum_abs / count;
  // A NaN anywhere makes the ratio NaN, which meets no tolerance.
  f.rel_rmse = sum_ref > 0.0f ? dmath::sqrt(sum_sq / sum_ref) : (sum_sq > 0.0f ? 1.0f : 0.0f);
  f.agreement = static_cast<float>(agree) / static_cast<float>(probes);
  return f;
}

ProbeFit measure_probe_fit(const MlpView& student, const ProbeSet& probes) {
  mlp_forward(student, probes.x, probes.count, probes.scratch_a, probes.scratch_b, probes.q_student);
  return probe_fit(probes.q_teacher, probes.q_student, probes.count, student.arch.outputs);
}

DistillResult distill(const TransferConfig& c, const MlpView& teacher, const MlpView& student,
                      const ReplayBuffer& replay, std::uint32_t batch, Rng& rng, const DqnWorkspace& ws,
                      const DistillMemory& mem, const ProbeSet& probes, const ProbeFit& start) {
  DistillResult r;
  r.fit = start;
  const float batch_f = static_cast<float>(batch);
  const std::size_t n = param_count(student.arch);
  for (std::size_t k = 0; k < n; ++k) {
    mem.adam_m[k] = 0.0f;
    mem.adam_v[k] = 0.0f;
  }
  float beta1_power = 1.0f, beta2_power = 1.0f;
  while (!fit_reached(c, r.fit) && r.steps < c.distill_max_steps) {
    const std::uint32_t inputs = student.arch.inputs;
    for (std::uint32_t k = 0; k < batch; ++k) draw_state(c, replay, mem, rng, ws.states + k * inputs);
    // The teacher's targets go where the Double-DQN update keeps Q_target(s').
    mlp_forward(teacher, ws.states, batch, ws.scratch_a, ws.scratch_b, ws.q_next_target);
    mlp_forward_keep(student, ws.states, batch, ws.hidden, ws.q, ws.scratch_a);
    const std::uint32_t actions = student.arch.outputs;
    const std::uint32_t outputs = batch * actions;
    // dJ/dQ_a = (e_a + w (e_a - mean_b e_b)) / N with e = Q_student - Q_teacher:
    // the squared error plus w times the squared error of the advantages
    // Q_a - mean_b Q_b, which decide the greedy action but are small next
    // to the Q level and would otherwise be fitted last.
    for (std::uint32_t k = 0; k < outputs; k += actions) {
      float e[kMaxActionCount];
      float e_sum = 0.0f;
      for (std::uint32_t a = 0; a < actions; ++a) {
        e[a] = ws.q[k + a] - ws.q_next_target[k + a];
        e_sum = e_sum + e[a];
      }
      const float e_mean = e_sum / static_cast<float>(actions);
      for (std::uint32_t a = 0; a < actions; ++a) {
        ws.dq[k + a] = (e[a] + c.distill_advantage_weight * (e[a] - e_mean)) / batch_f;
      }
    }
    mlp_backward(student, ws.states, batch, ws.hidden, ws.dq, ws.grads, ws.scratch_a, ws.scratch_b, ws.transpose);
    beta1_power = beta1_power * kAdamBeta1;
    beta2_power = beta2_power * kAdamBeta2;
    adam_step(student.params, ws.grads, mem.adam_m, mem.adam_v, n, c.distill_learning_rate, c.distill_grad_clip,
              beta1_power, beta2_power);
    r.steps += 1u;
    if (r.steps % c.distill_check_every == 0u || r.steps == c.distill_max_steps) {
      r.fit = measure_probe_fit(student, probes);
    }
  }
  return r;
}

}  // namespace nasdqn
