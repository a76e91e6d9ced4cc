// Adam (Kingma and Ba 2015) on clipped gradients, element by element: the
// optimizer of distillation, and of the DQN learner under
// dqn.optimizer = adam. Internal to the library.
#pragma once

#include <cstddef>

namespace nasdqn {

// Kingma and Ba's defaults.
constexpr float kAdamBeta1 = 0.9f;
constexpr float kAdamBeta2 = 0.999f;
constexpr float kAdamEpsilon = 1e-8f;

// One step: each gradient clipped to [-clip, clip], the moments updated, w
// moved by lr m_hat / (sqrt(v_hat) + epsilon). No reduction, so any
// vectorisation of the loop computes the same bits. beta1_power and
// beta2_power are beta^t for this 1-based step t, carried as running
// products by the caller.
void adam_step(float* w, const float* g, float* m, float* v, std::size_t n, float lr, float clip,
               float beta1_power, float beta2_power);

}  // namespace nasdqn
