// The Q-network: a multilayer perceptron over caller-owned parameter memory.
//
// Layout (one flat float array, see arch.h): for each layer l = 0..L, the
// weight matrix W[l] stored row-major by input (W[i][j] at i*n_out + j), then
// the bias b[l]. Keeping the output index innermost lets every kernel
// vectorise across output neurons while each output's sum runs over its
// inputs in one fixed order (see lib/src/kernels.h for the exact orders).
//
// Activations are batch-major: sample n's vector of width w starts at n*w.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/rng.h"

namespace nasdqn {

struct MlpView {
  ArchConfig arch;
  float* params = nullptr;  // param_count(arch) floats
};

// Section 2.2.2: zero biases; weights ~ N(0, s^2) with s^2 = 2/n_in for the
// ReLU family (He) and 2/(n_in + n_out) for tanh (Glorot). The linear output
// layer uses the same rule as the hidden layers of its network (the paper
// gives one rule per activation, not per layer). Draws are taken layer by
// layer, W row by row, from `init_rng`.
void mlp_init(const MlpView& net, Rng& init_rng);

// The weight standard deviation of layer `index` under the rule above.
float mlp_init_stddev(const ArchConfig& arch, std::size_t index);

// Batched forward pass keeping every hidden layer's output for backprop:
// hidden[l] receives batch*units floats (l = 0..L-1), q batch*outputs;
// scratch holds batch*units floats (or is null: same results, slower).
void mlp_forward_keep(const MlpView& net, const float* x, std::uint32_t batch,
                      float* const* hidden, float* q, float* scratch);

// Batched forward pass through two scratch buffers of batch*units floats.
void mlp_forward(const MlpView& net, const float* x, std::uint32_t batch,
                 float* scratch_a, float* scratch_b, float* q);

// Backpropagation (section 2.2.3): from dJ/dQ (batch*outputs, divided by
// the batch size) and the outputs kept by mlp_forward_keep, writes dJ/dw in
// the parameter layout. delta_a/delta_b are scratch of batch*units floats,
// transpose scratch of the largest layer's n_in*n_out floats.
void mlp_backward(const MlpView& net, const float* x, std::uint32_t batch,
                  const float* const* hidden, const float* dq, float* grads,
                  float* delta_a, float* delta_b, float* transpose);

// w <- w - alpha * clip(g, -C, C), element-wise.
void mlp_sgd_step(const MlpView& net, const float* grads, float learning_rate,
                  float clip);

// Greedy action: argmax over `count` Q-values, ties to the lowest index (a
// NaN never wins a comparison, so a NaN row yields the first non-NaN maximum
// or 0).
std::uint32_t argmax_action(const float* q, std::uint32_t count);

}  // namespace nasdqn
