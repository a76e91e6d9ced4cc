// The numeric kernels of the MLP, with their summation orders fixed here.
//
// The reference kernels (namespace ref, kernels_ref.cpp) *are* the library's
// arithmetic; the kernels the library runs (namespace kernels,
// kernels_fast.cpp) must produce the same bits, and tests/test_kernels.cpp
// compares them on random shapes. Each output
// is one chain of float operations in the order written below; kernels may
// vectorise across independent outputs, never reassociate a chain.
//
//   dense_forward   z[n][j] = b[j] + x[n][0]*W[0][j] + x[n][1]*W[1][j] + ...
//                   (acc = b[j]; for i ascending: acc = acc + x[n][i]*W[i][j])
//   activate        relu: z > 0 ? z : 0;  tanh: dmath::tanh(z);
//                   leaky: z > 0 ? z : 0.01*z
//   dense_grad      gW[i][j] = 0 + x[0][i]*d[0][j] + x[1][i]*d[1][j] + ...
//                   gb[j]    = 0 + d[0][j] + d[1][j] + ...   (n ascending)
//   dense_backprop  e[n][i] = (0 + W[i][0]*d[n][0] + W[i][1]*d[n][1] + ...)
//                             * act'(h[n][i])                (j ascending)
//                   act' from the stored output h: relu h>0 ? 1 : 0;
//                   leaky h>0 ? 1 : 0.01; tanh 1 - h*h
//   sgd_clipped     w = w - lr * clip(g, -C, C)
#pragma once

#include <cstddef>

#include "nasdqn/arch.h"

namespace nasdqn {
namespace kernels {

// The activation's derivative written in terms of its output h = act(z)
// (shared by both kernel sets; compiled with the library's flags).
inline float derivative_from_output(Activation act, float h) {
  switch (act) {
    case Activation::kRelu: return h > 0.0f ? 1.0f : 0.0f;
    case Activation::kLeakyRelu: return h > 0.0f ? 1.0f : 0.01f;
    case Activation::kTanh: return 1.0f - h * h;
  }
  return 0.0f;
}

// The plain reference loops: the judge of every faster kernel.
namespace ref {

void dense_forward(const float* __restrict w, const float* __restrict b,
                   const float* __restrict x, float* __restrict z, std::size_t batch,
                   std::size_t n_in, std::size_t n_out);

void activate(Activation act, float* z, std::size_t count);

void dense_grad(const float* __restrict x, const float* __restrict d,
                float* __restrict gw, float* __restrict gb, std::size_t batch,
                std::size_t n_in, std::size_t n_out);

void dense_backprop(const float* __restrict w, const float* __restrict d,
                    const float* __restrict h_prev, Activation act,
                    float* __restrict e_prev, std::size_t batch, std::size_t n_in,
                    std::size_t n_out);

void sgd_clipped(float* __restrict params, const float* __restrict grads,
                 std::size_t count, float learning_rate, float clip);

}  // namespace ref

// The kernels the library runs: register-blocked, bit-identical to ref.
// `scratch` (batch * n_in floats, or null) lets a narrow layer (the 3
// Q-values) run its lanes over samples instead of outputs.
void dense_forward(const float* __restrict w, const float* __restrict b,
                   const float* __restrict x, float* __restrict z, std::size_t batch,
                   std::size_t n_in, std::size_t n_out, float* __restrict scratch);

void activate(Activation act, float* z, std::size_t count);

void dense_grad(const float* __restrict x, const float* __restrict d,
                float* __restrict gw, float* __restrict gb, std::size_t batch,
                std::size_t n_in, std::size_t n_out);

// `wt` is scratch of n_in * n_out floats (the transposed weights).
void dense_backprop(const float* __restrict w, const float* __restrict d,
                    const float* __restrict h_prev, Activation act,
                    float* __restrict e_prev, float* __restrict wt, std::size_t batch,
                    std::size_t n_in, std::size_t n_out);

void sgd_clipped(float* __restrict params, const float* __restrict grads,
                 std::size_t count, float learning_rate, float clip);

}  // namespace kernels
}  // namespace nasdqn
