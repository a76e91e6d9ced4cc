// What a new network starts from when the architecture changes (Algorithm 1,
// line 25), and how closely it computes the old network's Q-function.
//
// The paper copies the overlapping block of every layer (`overlap`): cheap,
// but the result computes an unrelated function (after a depth change the
// copied output layer even reads another layer), so every switch throws
// away most of what was learned. The other modes keep it:
//
//   preserve  exact where the mathematics allows, `overlap` elsewhere:
//             - widening U -> U' (any activation): the old units keep their
//               weights, new units keep their fresh random incoming weights
//               and get ZERO outgoing weights, so they add exactly 0 to every
//               sum until training moves them (the ReDo-style choice; see
//               transfer_weights_preserve for why not Net2Wider);
//             - deepening L -> L' with ReLU: identity layers (W = I, b = 0)
//               before the output layer, which keeps reading the features it
//               was trained on (ReLU(h) = h for h >= 0 makes this exact).
//             Narrowing, fewer layers, another activation, or deepening with
//             tanh / LeakyReLU have no exact transform: `overlap` is used
//             and the decision record says the transfer was inexact.
//   distill   after the transfer, minibatch steps (Adam) that regress the
//             new network's three Q-values onto the old network's on states
//             drawn from the replay memory before it is pruned, and from the
//             probe box (policy distillation).
//   preserve+distill  both: distillation has nothing to do for an exact
//             transfer and repairs the inexact ones.
//
// Caller-owned memory only: the old network is still in the other pool
// slot and distillation runs in the update's workspace; a distilling mode
// adds Adam's two moment buffers to the trainer's footprint (`distillation`).
#pragma once

#include <cstdint>

#include "nasdqn/mlp.h"
#include "nasdqn/status.h"

namespace nasdqn {

enum class TransferMode : std::uint8_t {
  kOverlap = 0,          // Algorithm 1 as written (the default)
  kPreserve = 1,
  kDistill = 2,
  kPreserveDistill = 3,
};

constexpr int kTransferModeCount = 4;

// Every parameter of the transfer, with its default and unit. The
// distillation defaults come from a small sweep on one NAS-DQN run (seed 1,
// its switches at episodes 400 and 600; lib/README.md, "Distillation", has
// the numbers): plain SGD left the relative RMSE at 0.10-0.38
// after 2000 steps, Adam reached 0.4-1.4% in every setting, and step 3e-3
// with advantage weight 30 gave the best greedy agreement.
struct TransferConfig {
  TransferMode mode = TransferMode::kOverlap;
  // Distillation (modes distill and preserve+distill). It stops as soon as
  // both targets hold on the probe states, checked every `distill_check_every`
  // steps (and before the first step), or after `distill_max_steps` steps.
  float distill_tolerance = 0.01f;    // relative RMSE of Q on the probes, (0, 1]
  float distill_agreement = 0.99f;    // fraction of probes with the same greedy action, [0, 1]
  std::uint32_t distill_max_steps = 2000;   // step cap, 1..1000000
  std::uint32_t distill_check_every = 25;   // steps between probe checks, >= 1
  float distill_learning_rate = 3e-3f;      // Adam step size on the distillation loss, > 0
  float distill_grad_clip = 10.0f;          // element-wise gradient clip, > 0
  // Share of each distillation batch drawn uniformly from the probe box
  // (probe_theta, probe_omega) instead of the replay memory, [0, 1]. The
  // replay holds the states the agent visits (near upright on the balance
  // task); the probes span a wider box, so a replay-only fit leaves the
  // function unmatched where the probes judge it.
  float distill_box_fraction = 0.5f;
  // Weight of the advantage term of the loss (see distill.cpp): the greedy
  // action follows the small differences between the three Q-values, not
  // their level, >= 0.
  float distill_advantage_weight = 30.0f;
  // Guard (any mode): refuse a switch whose transfer (and distillation)
  // still leaves the relative RMSE on the probes above this bound; the old
  // network stays and the replay is not pruned.
  bool guard = false;
  float guard_max_relative_drift = 0.05f;   // >= 0
};

Status transfer_config_validate(const TransferConfig& config);

// "overlap", "preserve", "distill", "preserve+distill".
const char* transfer_mode_name(TransferMode mode);

// Whether `mode` uses the preserving transform / distillation.
constexpr bool transfer_preserves(TransferMode m) {
  return m == TransferMode::kPreserve || m == TransferMode::kPreserveDistill;
}
constexpr bool transfer_distills(TransferMode m) {
  return m == TransferMode::kDistill || m == TransferMode::kPreserveDistill;
}

// True when transfer_weights_preserve computes `from`'s function exactly in
// `to`: same activation, U' >= U, and L' == L, or L' > L with ReLU.
bool transfer_is_exact(const ArchConfig& from, const ArchConfig& to);

// Copies the overlapping blocks of `from` into `to` (Algorithm 1, line 25):
// hidden layer l of both networks -> the common rows x columns of W and the
// common prefix of b; the output layer -> the output layer likewise.
// Everything else in `to` is left as it was (its fresh initialisation).
void transfer_weights(const MlpView& from, const MlpView& to);

// The function-preserving transfer when transfer_is_exact(from, to), else
// transfer_weights. `to` must hold a fresh initialisation (its new units'
// incoming weights are kept). Returns whether the transfer was exact.
bool transfer_weights_preserve(const MlpView& from, const MlpView& to);

}  // namespace nasdqn
