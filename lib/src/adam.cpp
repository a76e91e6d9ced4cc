#include "adam.h"

#include "nasdqn/dmath.h"

namespace nasdqn {

void adam_step(float* w, const float* g, float* m, float* v, std::size_t n, float lr, float clip,
               float beta1_power, float beta2_power) {
  const float c1 = 1.0f - beta1_power;
  const float c2 = 1.0f - beta2_power;
  for (std::size_t k = 0; k < n; ++k) {
    float gk = g[k];
    gk = gk > clip ? clip : gk;
    gk = gk < -clip ? -clip : gk;
    m[k] = kAdamBeta1 * m[k] + (1.0f - kAdamBeta1) * gk;
    v[k] = kAdamBeta2 * v[k] + (1.0f - kAdamBeta2) * (gk * gk);
    const float m_hat = m[k] / c1;
    const float v_hat = v[k] / c2;
    w[k] = w[k] - lr * m_hat / (dmath::sqrt(v_hat) + kAdamEpsilon);
  }
}

}  // namespace nasdqn
