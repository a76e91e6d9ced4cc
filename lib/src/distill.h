// Distillation of the old online network's Q-function into the new one
// after an architecture switch (modes distill and preserve+distill of
// nasdqn/transfer.h), and the probe-state measure of how closely two
// networks agree. Internal: the trainer calls it with its own buffers.
#pragma once

#include <cstdint>

#include "nasdqn/dqn.h"
#include "nasdqn/mlp.h"
#include "nasdqn/plant.h"
#include "nasdqn/replay.h"
#include "nasdqn/rng.h"
#include "nasdqn/transfer.h"

namespace nasdqn {

// How far a student's Q-values are from a teacher's on the probe states,
// over all probes x 3 actions.
struct ProbeFit {
  float max_abs = 0.0f;    // max |Q_s - Q_t|
  float mean_abs = 0.0f;   // mean |Q_s - Q_t|
  float rel_rmse = 0.0f;   // sqrt(sum (Q_s - Q_t)^2 / sum Q_t^2); 0 when both are 0
  float agreement = 1.0f;  // fraction of probes whose greedy actions agree
};

// q_teacher and q_student hold `probes` rows of `actions` Q-values. Sums
// run in probe order, actions inner.
ProbeFit probe_fit(const float* q_teacher, const float* q_student, std::uint32_t probes, std::uint32_t actions);

// The probe states and buffers the distillation checks its progress with.
struct ProbeSet {
  const float* x = nullptr;        // probes * observation size
  std::uint32_t count = 0;
  const float* q_teacher = nullptr;  // the teacher's Q on x, computed by the caller
  float* q_student = nullptr;        // probes * action count, overwritten
  float* scratch_a = nullptr;        // probes * max_units
  float* scratch_b = nullptr;
};

// Adam's two moment buffers (max_params floats each, carved by the trainer
// only when its transfer mode distils), and the plant and the probes' box
// that distillation may also draw synthetic states from
// (plant_synthetic_observation).
struct DistillMemory {
  float* adam_m = nullptr;
  float* adam_v = nullptr;
  const PlantConfig* plant = nullptr;
  ProbeBox box;
};

struct DistillResult {
  std::uint32_t steps = 0;  // SGD steps taken
  ProbeFit fit;             // of the student after the last step
};

// Minibatch Adam on J = 1/(2N) sum_n sum_a [e_a^2 + w (e_a - mean_b e_b)^2],
// e = Q_student(s_n, .) - Q_teacher(s_n, .), w = distill_advantage_weight,
// over states drawn (with replacement, in batch order) from `replay`, or
// with probability distill_box_fraction uniformly from the probe box, with
// `rng`; forward and backward through the same kernels as training;
// element-wise gradient clip and step size from `config`. `start` is the
// student's probe fit now (the caller has measured it for the record).
// Stops when the probe fit meets distill_tolerance and distill_agreement
// (checked before the first step and every distill_check_every steps) or
// after distill_max_steps. `replay` must not be empty; batch <= the
// workspace's batch.
DistillResult distill(const TransferConfig& config, const MlpView& teacher, const MlpView& student,
                      const ReplayBuffer& replay, std::uint32_t batch, Rng& rng, const DqnWorkspace& ws,
                      const DistillMemory& memory, const ProbeSet& probes, const ProbeFit& start);

// The probe fit of `student` against probes.q_teacher (one forward pass).
ProbeFit measure_probe_fit(const MlpView& student, const ProbeSet& probes);

}  // namespace nasdqn
