#include "nasdqn/dqn.h"

#include "adam.h"
#include "checks.h"

namespace nasdqn {

Status dqn_validate(const DqnConfig& c) {
  NASDQN_RETURN_IF_ERROR(check_in_range(c.gamma, 0.0f, 1.0f, "dqn.gamma must be finite and in [0, 1]"));
  if (c.batch_size < 1u || c.batch_size > 4096u) {
    return make_error(StatusCode::kInvalidArgument, "dqn.batch_size must be in 1..4096");
  }
  if (c.replay_capacity < 1u || c.replay_capacity > (1u << 24)) {
    return make_error(StatusCode::kInvalidArgument, "dqn.replay_capacity must be in 1..16777216");
  }
  if (c.learning_starts > c.replay_capacity) {
    return make_error(StatusCode::kInvalidArgument,
                      "dqn.learning_starts must be <= dqn.replay_capacity (or no update ever runs)");
  }
  if (c.target_sync_steps < 1u) {
    return make_error(StatusCode::kInvalidArgument, "dqn.target_sync_steps must be >= 1");
  }
  NASDQN_RETURN_IF_ERROR(check_positive(c.learning_rate, "dqn.learning_rate must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.grad_clip, "dqn.grad_clip must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_positive(c.huber_delta, "dqn.huber_delta must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_start, 0.0f, 1.0f, "dqn.epsilon_start must be in [0, 1]"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_decay, 0.0f, 1.0f, "dqn.epsilon_decay must be in [0, 1]"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_min, 0.0f, 1.0f, "dqn.epsilon_min must be in [0, 1]"));
  if (c.epsilon_min > c.epsilon_start) {
    return make_error(StatusCode::kInvalidArgument, "dqn.epsilon_min must be <= dqn.epsilon_start");
  }
  if (c.finite_check_every < 1u) {
    return make_error(StatusCode::kInvalidArgument, "dqn.finite_check_every must be >= 1 (updates between scans)");
  }
  if (static_cast<int>(c.optimizer) >= kDqnOptimizerCount) {
    return make_error(StatusCode::kInvalidArgument, "dqn.optimizer must be sgd or adam");
  }
  return ok_status();
}

const char* dqn_optimizer_name(DqnOptimizer optimizer) {
  switch (optimizer) {
    case DqnOptimizer::kSgd: return "sgd";
    case DqnOptimizer::kAdam: return "adam";
  }
  return "unknown";
}

void adam_moments_reset(AdamMoments& a, std::size_t count) {
  for (std::size_t k = 0; k < count && a.m != nullptr; ++k) {
    a.m[k] = 0.0f;
    a.v[k] = 0.0f;
  }
  a.beta1_power = 1.0f;
  a.beta2_power = 1.0f;
}

DqnLearnResult dqn_update(const DqnConfig& c, const MlpView& online, const MlpView& target,
                          const ReplayBuffer& replay, Rng& replay_rng, const DqnWorkspace& ws, AdamMoments* adam) {
  dqn_gather(c, replay, replay_rng, ws);
  return dqn_learn(c, online, target, ws, adam);
}

void dqn_gather(const DqnConfig& c, const ReplayBuffer& replay, Rng& replay_rng, const DqnWorkspace& ws) {
  const std::uint32_t n = c.batch_size;
  const std::uint32_t size = replay.observation_size;
  // Indices are drawn in batch order.
  for (std::uint32_t k = 0; k < n; ++k) {
    const TransitionView t = replay_at(replay, replay_sample_index(replay, replay_rng));
    for (std::uint32_t d = 0; d < size; ++d) {
      ws.states[k * size + d] = t.state[d];
      ws.next_states[k * size + d] = t.next_state[d];
    }
    ws.rewards[k] = t.reward;
    ws.actions[k] = t.action;
    ws.dones[k] = transition_bootstraps(t.end, c.bootstrap_on_time_limit) ? 0u : 1u;
  }
}

DqnLearnResult dqn_learn(const DqnConfig& c, const MlpView& online, const MlpView& target,
                         const DqnWorkspace& ws, AdamMoments* adam) {
  const std::uint32_t n = c.batch_size;
  // Double DQN target: the online network picks a', the target network
  // evaluates it.
  mlp_forward(online, ws.next_states, n, ws.scratch_a, ws.scratch_b, ws.q_next_online);
  mlp_forward(target, ws.next_states, n, ws.scratch_a, ws.scratch_b, ws.q_next_target);
  mlp_forward_keep(online, ws.states, n, ws.hidden, ws.q, ws.scratch_a);

  // dJ/dQ(s_i, a_i) = -clip(y_i - Q, -delta, delta) / N; zero for the other
  // actions. N is applied here so the backward pass needs no extra scaling.
  const float batch_f = static_cast<float>(n);
  DqnLearnResult result;
  float loss_sum = 0.0f;
  const float delta = c.huber_delta;
  const std::uint32_t actions = online.arch.outputs;
  for (std::uint32_t k = 0; k < n; ++k) {
    const float* q_next = ws.q_next_online + k * actions;
    const std::uint32_t a_star = argmax_action(q_next, actions);
    float y = ws.rewards[k];
    if (ws.dones[k] == 0u) y = y + c.gamma * ws.q_next_target[k * actions + a_star];
    float err = y - ws.q[k * actions + ws.actions[k]];
    // The Huber loss of the raw error (its gradient is the clipped error
    // below): 0.5 e^2 within delta, delta (|e| - 0.5 delta) beyond.
    const float abs_err = err < 0.0f ? -err : err;
    loss_sum = loss_sum + (abs_err <= delta ? 0.5f * abs_err * abs_err : delta * (abs_err - 0.5f * delta));
    result.td_finite = result.td_finite && is_finite(err);
    err = err < -c.huber_delta ? -c.huber_delta : err;
    err = err > c.huber_delta ? c.huber_delta : err;
    for (std::uint32_t a = 0; a < actions; ++a) ws.dq[k * actions + a] = 0.0f;
    ws.dq[k * actions + ws.actions[k]] = -err / batch_f;
  }

  mlp_backward(online, ws.states, n, ws.hidden, ws.dq, ws.grads, ws.scratch_a, ws.scratch_b, ws.transpose);
  if (c.optimizer == DqnOptimizer::kAdam && adam != nullptr) {
    adam->beta1_power = adam->beta1_power * kAdamBeta1;
    adam->beta2_power = adam->beta2_power * kAdamBeta2;
    adam_step(online.params, ws.grads, adam->m, adam->v, param_count(online.arch), c.learning_rate, c.grad_clip,
              adam->beta1_power, adam->beta2_power);
  } else {
    mlp_sgd_step(online, ws.grads, c.learning_rate, c.grad_clip);
  }
  result.mean_loss = loss_sum / batch_f;
  return result;
}

std::uint32_t dqn_select_action(const MlpView& online, const float* observation, float epsilon,
                                Rng& explore_rng, float* scratch_a, float* scratch_b,
                                float* q_out) {
  const float u = rng_uniform01(explore_rng);
  if (u < epsilon) return rng_below(explore_rng, online.arch.outputs);
  mlp_forward(online, observation, 1, scratch_a, scratch_b, q_out);
  return argmax_action(q_out, online.arch.outputs);
}

}  // namespace nasdqn
