// Reference kernels: the plain loops that define the library's arithmetic.
// Loop order keeps the output index innermost and contiguous so compilers
// vectorise across outputs without touching any sum's order.
#include "kernels.h"

#include "nasdqn/dmath.h"

namespace nasdqn {
namespace kernels {
namespace ref {

void dense_forward(const float* __restrict w, const float* __restrict b,
                   const float* __restrict x, float* __restrict z, std::size_t batch,
                   std::size_t n_in, std::size_t n_out) {
  for (std::size_t n = 0; n < batch; ++n) {
    float* __restrict zn = z + n * n_out;
    const float* __restrict xn = x + n * n_in;
    for (std::size_t j = 0; j < n_out; ++j) zn[j] = b[j];
    for (std::size_t i = 0; i < n_in; ++i) {
      const float xi = xn[i];
      const float* __restrict wi = w + i * n_out;
      for (std::size_t j = 0; j < n_out; ++j) zn[j] = zn[j] + xi * wi[j];
    }
  }
}

void activate(Activation act, float* z, std::size_t count) {
  switch (act) {
    case Activation::kRelu:
      for (std::size_t k = 0; k < count; ++k) z[k] = z[k] > 0.0f ? z[k] : 0.0f;
      return;
    case Activation::kLeakyRelu:
      for (std::size_t k = 0; k < count; ++k) z[k] = z[k] > 0.0f ? z[k] : 0.01f * z[k];
      return;
    case Activation::kTanh:
      for (std::size_t k = 0; k < count; ++k) z[k] = dmath::tanh(z[k]);
      return;
  }
}

void dense_grad(const float* __restrict x, const float* __restrict d,
                float* __restrict gw, float* __restrict gb, std::size_t batch,
                std::size_t n_in, std::size_t n_out) {
  for (std::size_t k = 0; k < n_in * n_out; ++k) gw[k] = 0.0f;
  for (std::size_t j = 0; j < n_out; ++j) gb[j] = 0.0f;
  for (std::size_t n = 0; n < batch; ++n) {
    const float* __restrict xn = x + n * n_in;
    const float* __restrict dn = d + n * n_out;
    for (std::size_t i = 0; i < n_in; ++i) {
      const float xi = xn[i];
      float* __restrict gwi = gw + i * n_out;
      for (std::size_t j = 0; j < n_out; ++j) gwi[j] = gwi[j] + xi * dn[j];
    }
    for (std::size_t j = 0; j < n_out; ++j) gb[j] = gb[j] + dn[j];
  }
}

void dense_backprop(const float* __restrict w, const float* __restrict d,
                    const float* __restrict h_prev, Activation act,
                    float* __restrict e_prev, std::size_t batch, std::size_t n_in,
                    std::size_t n_out) {
  for (std::size_t n = 0; n < batch; ++n) {
    const float* __restrict dn = d + n * n_out;
    for (std::size_t i = 0; i < n_in; ++i) {
      const float* __restrict wi = w + i * n_out;
      float acc = 0.0f;
      for (std::size_t j = 0; j < n_out; ++j) acc = acc + wi[j] * dn[j];
      e_prev[n * n_in + i] = acc * derivative_from_output(act, h_prev[n * n_in + i]);
    }
  }
}

void sgd_clipped(float* __restrict params, const float* __restrict grads,
                 std::size_t count, float learning_rate, float clip) {
  const float lo = -clip;
  for (std::size_t k = 0; k < count; ++k) {
    float g = grads[k];
    g = g < lo ? lo : g;
    g = g > clip ? clip : g;
    params[k] = params[k] - learning_rate * g;
  }
}

}  // namespace ref
}  // namespace kernels
}  // namespace nasdqn
