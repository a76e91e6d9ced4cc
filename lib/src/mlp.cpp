#include "nasdqn/mlp.h"

#include "dassert.h"
#include "kernels.h"
#include "nasdqn/dmath.h"

namespace nasdqn {

float mlp_init_stddev(const ArchConfig& arch, std::size_t index) {
  const float n_in = static_cast<float>(layer_inputs(arch, index));
  const float n_out = static_cast<float>(layer_outputs(arch, index));
  const float variance =
      arch.activation == Activation::kTanh ? 2.0f / (n_in + n_out) : 2.0f / n_in;
  return dmath::sqrt(variance);
}

void mlp_init(const MlpView& net, Rng& init_rng) {
  const ArchConfig& a = net.arch;
  for (std::size_t l = 0; l <= a.layers; ++l) {
    float* w = net.params + layer_param_offset(a, l);
    const std::size_t n_w = layer_inputs(a, l) * layer_outputs(a, l);
    const float stddev = mlp_init_stddev(a, l);
    for (std::size_t k = 0; k < n_w; ++k) w[k] = stddev * rng_normal(init_rng);
    float* b = w + n_w;
    for (std::size_t j = 0; j < layer_outputs(a, l); ++j) b[j] = 0.0f;
  }
}

namespace {
// The forward pass both entry points share: layer l writes hidden_out(l)
// (q for the output layer) with scratch_for(l) for the narrow kernel.
template <typename HiddenOut, typename ScratchFor>
void forward_layers(const MlpView& net, const float* x, std::uint32_t batch, float* q,
                    HiddenOut hidden_out, ScratchFor scratch_for) {
  const ArchConfig& a = net.arch;
  const float* in = x;
  std::size_t consumed = 0;  // parameters the layers so far have read
  for (std::size_t l = 0; l <= a.layers; ++l) {
    const float* w = net.params + layer_param_offset(a, l);
    NASDQN_DASSERT(w == net.params + consumed);  // layers follow each other without gaps
    const std::size_t n_in = layer_inputs(a, l);
    const std::size_t n_out = layer_outputs(a, l);
    const bool is_output = l == a.layers;
    float* out = is_output ? q : hidden_out(l);
    kernels::dense_forward(w, w + n_in * n_out, in, out, batch, n_in, n_out, scratch_for(l, is_output));
    if (!is_output) kernels::activate(a.activation, out, batch * n_out);
    in = out;
    consumed += n_in * n_out + n_out;
  }
  // The pass read exactly the network's parameters (genann's check).
  NASDQN_DASSERT(consumed == param_count(a));
  (void)consumed;
}
}  // namespace

void mlp_forward_keep(const MlpView& net, const float* x, std::uint32_t batch,
                      float* const* hidden, float* q, float* scratch) {
  forward_layers(
      net, x, batch, q, [hidden](std::size_t l) { return hidden[l]; },
      [scratch](std::size_t, bool) { return scratch; });
}

void mlp_forward(const MlpView& net, const float* x, std::uint32_t batch, float* scratch_a,
                 float* scratch_b, float* q) {
  forward_layers(
      net, x, batch, q, [=](std::size_t l) { return l % 2 == 0 ? scratch_a : scratch_b; },
      // The ping-pong buffer not holding this layer's input is free only for
      // the output layer (it is the one this layer would write if it were
      // hidden). A hidden layer writes that very buffer, so it gets no
      // scratch: the narrow kernel's transposed input would alias its
      // outputs (a path taken with AVX2 by 8-unit layers at batch >= 16,
      // with AVX-512 by 8- and 16-unit layers at batch >= 32).
      [=](std::size_t l, bool is_output) -> float* {
        return is_output ? (l % 2 == 0 ? scratch_a : scratch_b) : nullptr;
      });
}

void mlp_backward(const MlpView& net, const float* x, std::uint32_t batch,
                  const float* const* hidden, const float* dq, float* grads, float* delta_a,
                  float* delta_b, float* transpose) {
  const ArchConfig& a = net.arch;
  const float* delta = dq;
  for (std::size_t l = a.layers + 1u; l-- > 0;) {
    const float* w = net.params + layer_param_offset(a, l);
    float* gw = grads + layer_param_offset(a, l);
    const std::size_t n_in = layer_inputs(a, l);
    const std::size_t n_out = layer_outputs(a, l);
    const float* layer_input = l == 0 ? x : hidden[l - 1];
    kernels::dense_grad(layer_input, delta, gw, gw + n_in * n_out, batch, n_in, n_out);
    if (l == 0) break;
    // The error of the layer below: eps(l-1) = (W eps(l)) (.) act'(z(l-1)).
    float* e_prev = (l % 2 == 0) ? delta_a : delta_b;
    kernels::dense_backprop(w, delta, hidden[l - 1], a.activation, e_prev, transpose, batch, n_in, n_out);
    delta = e_prev;
  }
}

void mlp_sgd_step(const MlpView& net, const float* grads, float learning_rate, float clip) {
  kernels::sgd_clipped(net.params, grads, param_count(net.arch), learning_rate, clip);
}

std::uint32_t argmax_action(const float* q, std::uint32_t count) {
  std::uint32_t best = 0;
  for (std::uint32_t k = 1; k < count; ++k) {
    if (q[k] > q[best]) best = k;
  }
  return best;
}

}  // namespace nasdqn
