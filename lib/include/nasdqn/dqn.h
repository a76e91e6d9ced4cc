// The Double-DQN learner (paper, sections 2.2.3 and 2.3.1).
//
// One update: sample a minibatch uniformly (with replacement) from the replay
// ring, compute y = r + gamma * Q_target(s', argmax_a Q_online(s', a)) (y = r
// for terminal transitions), take the Huber gradient -clip(y - Q, -d, d)
// averaged over the batch, backpropagate, clip every gradient element to
// [-C, C] and take a plain SGD step.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/mlp.h"
#include "nasdqn/replay.h"
#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace nasdqn {

// The learner's step on the clipped gradients: the paper's plain SGD, or
// Adam (Kingma and Ba's betas, 0.9 and 0.999, and epsilon 1e-8) with the
// same learning rate and clip, for plants whose returns SGD at a constant
// rate does not hold (CartPole: apps/reference-run/README.md).
enum class DqnOptimizer : std::uint8_t {
  kSgd = 0,
  kAdam = 1,
};
constexpr int kDqnOptimizerCount = 2;

// "sgd", "adam"; "unknown" outside the enum.
const char* dqn_optimizer_name(DqnOptimizer optimizer);

// Adam's moments of the network being trained and the running products
// beta^t of its bias correction; they start at zero (and 1) with every new
// network.
struct AdamMoments {
  float* m = nullptr;  // max_params floats, carved by the trainer
  float* v = nullptr;
  float beta1_power = 1.0f;
  float beta2_power = 1.0f;
};

// Zeroes the first `count` moments and restarts the bias correction.
void adam_moments_reset(AdamMoments& moments, std::size_t count);

// Every learner hyperparameter, with the paper's default where it gives one.
struct DqnConfig {
  float gamma = 0.99f;                  // discount, [0, 1]
  std::uint32_t batch_size = 64;        // N, 1..4096
  std::uint32_t replay_capacity = 50000;  // transitions, 1..2^24
  std::uint32_t learning_starts = 1000; // updates begin once D holds this many
  std::uint32_t target_sync_steps = 500;  // w- <- w every this many env steps
  float learning_rate = 1e-3f;          // alpha, > 0
  float grad_clip = 1.0f;               // C, element-wise, > 0
  float huber_delta = 1.0f;             // delta of the Huber loss, > 0
  float epsilon_start = 1.0f;           // epsilon-greedy, per episode:
  float epsilon_decay = 0.995f;         //   eps <- max(eps_min, eps * decay)
  float epsilon_min = 0.01f;            //   after every episode
  // The paper treats the end of the horizon as terminal (y = r on the last
  // step). true bootstraps through the time limit instead (Gymnasium's
  // truncation convention).
  bool bootstrap_on_time_limit = false;
  // Updates between the trainer's scans of the learning networks'
  // parameters for NaN/Inf (>= 1; the scan also runs at every episode end).
  // 1, every update: the scan reads each parameter once, against the
  // update's forward and backward passes over batch_size samples (about
  // 3 x batch_size multiply-adds per parameter), well under 1% of it at
  // the paper's batch of 64. A larger value trades detection latency for
  // that sliver on tiny batches.
  std::uint32_t finite_check_every = 1;
  DqnOptimizer optimizer = DqnOptimizer::kSgd;  // plain SGD, as the paper
};

Status dqn_validate(const DqnConfig& config);

// Scratch memory of one update, carved from the trainer's arena. Every
// buffer is sized for the largest network the trainer may build.
struct DqnWorkspace {
  float* states = nullptr;        // batch * observation size
  float* next_states = nullptr;   // batch * observation size
  float* rewards = nullptr;       // batch
  std::uint8_t* actions = nullptr;// batch
  std::uint8_t* dones = nullptr;  // batch, 1: no bootstrap (transition_bootstraps)
  float* hidden[kMaxHiddenLayers] = {};  // batch * max_units each
  float* scratch_a = nullptr;     // batch * max_units
  float* scratch_b = nullptr;     // batch * max_units
  float* q = nullptr;             // batch * action count, Q_online(s)
  float* q_next_online = nullptr; // batch * action count
  float* q_next_target = nullptr; // batch * action count
  float* dq = nullptr;            // batch * action count, dJ/dQ
  float* grads = nullptr;         // max_params
  float* transpose = nullptr;     // largest layer's n_in*n_out: transposed weights in backprop
};

// What one update measured, beside the update itself (which it does not
// change): the mean Huber loss of its minibatch, over the TD errors before
// the Huber clip, summed in batch order; and whether every TD error was
// finite (a NaN or Inf TD error is the first sign of divergence).
struct DqnLearnResult {
  float mean_loss = 0.0f;
  bool td_finite = true;
};

// One minibatch update of `online` (target is read only): dqn_gather, then
// dqn_learn. `adam` is the network's moments under dqn.optimizer = adam
// (ignored, and may be null, under SGD).
DqnLearnResult dqn_update(const DqnConfig& config, const MlpView& online, const MlpView& target,
                          const ReplayBuffer& replay, Rng& replay_rng, const DqnWorkspace& ws,
                          AdamMoments* adam = nullptr);

// Draws a minibatch (batch_size indices in batch order) into ws.states,
// next_states, rewards, actions and dones.
void dqn_gather(const DqnConfig& config, const ReplayBuffer& replay, Rng& replay_rng, const DqnWorkspace& ws);

// One update of `online` on the minibatch already in `ws` (read only there):
// several learners can train on one gather, as the race agent's do.
DqnLearnResult dqn_learn(const DqnConfig& config, const MlpView& online, const MlpView& target,
                         const DqnWorkspace& ws, AdamMoments* adam = nullptr);

// epsilon-greedy action for one observation: one uniform draw u; u < epsilon
// explores with a second draw uniform over the network's actions, otherwise
// argmax Q. scratch_a/scratch_b hold max_units floats each, q_out one float
// per action.
std::uint32_t dqn_select_action(const MlpView& online, const float* observation,
                                float epsilon, Rng& explore_rng, float* scratch_a,
                                float* scratch_b, float* q_out);

}  // namespace nasdqn
