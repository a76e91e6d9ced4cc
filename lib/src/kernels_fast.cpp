// Register-blocked kernels: the same arithmetic as kernels_ref.cpp, faster.
//
// Every output is still one chain of float operations in the reference
// order (bias or 0, then inputs in ascending order). What changes is only
// which chains run side by side: a tile of kTileRows x kTileCols outputs
// keeps its accumulators in registers while the shared index k walks the
// inputs once, so each weight row loaded from memory serves kTileRows
// samples and each input value serves kTileCols outputs. The column loop is
// written so compilers vectorise it across outputs; no sum is reassociated,
// which tests/test_kernels.cpp checks bit for bit against the reference.
#include "kernels.h"

#include "float_env.h"
#include "nasdqn/dmath.h"
#include "simd.h"

namespace nasdqn {
namespace kernels {
namespace {

// Tiles of kTileRows rows x kTileVecs vectors of outputs: 8 accumulator
// registers plus the loaded weight vectors fit every target's register file.
constexpr std::size_t kTileRows = 4;
constexpr std::size_t kTileVecs = 2;
constexpr std::size_t kTileCols = kTileVecs * simd::kLanes;

// C(r, col) = start + sum_k A(r, k) * B[k][col], k ascending, with
//   A(r, k)   = a[r * a_row + k * a_k]      (read one value at a time)
//   B[k][col] = b[k * ldb + col]            (contiguous in col: vectorised)
//   C(r, col) = c[r * c_row + col * c_col]
//   start     = init[col], or init[r] when init_per_row, or +0 (init null).
// Lanes hold neighbouring columns; each lane's chain is the scalar chain
// (IEEE multiplication commutes, so B*A equals A*B bit for bit).
struct Chains {
  const float* a;
  std::size_t a_row, a_k;
  const float* b;
  std::size_t ldb;
  const float* init;
  bool init_per_row;
  float* c;
  std::size_t c_row, c_col;
  std::size_t rows, cols, depth;

  float start(std::size_t r, std::size_t col) const {
    if (init == nullptr) return 0.0f;
    return init_per_row ? init[r] : init[col];
  }
  float one_chain(std::size_t r, std::size_t col) const {
    float acc = start(r, col);
    for (std::size_t k = 0; k < depth; ++k) acc = acc + a[r * a_row + k * a_k] * b[k * ldb + col];
    return acc;
  }
  simd::Vec start_vec(std::size_t r, std::size_t col) const {
    simd::Vec v{};
    if (init != nullptr && !init_per_row) return simd::load(init + col);
    if (init != nullptr) {
      for (std::size_t l = 0; l < simd::kLanes; ++l) v[l] = init[r];
    }
    return v;
  }
  void store_vec(std::size_t r, std::size_t col, simd::Vec v) const {
    float* out = c + r * c_row + col * c_col;
    if (c_col == 1) {
      simd::store(out, v);
    } else {
      for (std::size_t l = 0; l < simd::kLanes; ++l) out[l * c_col] = v[l];
    }
  }
};

void run_chains(const Chains& g) {
  using simd::Vec;
  std::size_t col = 0;
  if (simd::kEnabled) {
    for (; col + kTileCols <= g.cols; col += kTileCols) {
      std::size_t r = 0;
      for (; r + kTileRows <= g.rows; r += kTileRows) {
        Vec acc[kTileRows][kTileVecs];
        for (std::size_t i = 0; i < kTileRows; ++i) {
          for (std::size_t v = 0; v < kTileVecs; ++v) acc[i][v] = g.start_vec(r + i, col + v * simd::kLanes);
        }
        for (std::size_t k = 0; k < g.depth; ++k) {
          const float* bk = g.b + k * g.ldb + col;
          Vec bv[kTileVecs];
          for (std::size_t v = 0; v < kTileVecs; ++v) bv[v] = simd::load(bk + v * simd::kLanes);
          for (std::size_t i = 0; i < kTileRows; ++i) {
            const float av = g.a[(r + i) * g.a_row + k * g.a_k];
            for (std::size_t v = 0; v < kTileVecs; ++v) acc[i][v] = acc[i][v] + bv[v] * av;
          }
        }
        for (std::size_t i = 0; i < kTileRows; ++i) {
          for (std::size_t v = 0; v < kTileVecs; ++v) g.store_vec(r + i, col + v * simd::kLanes, acc[i][v]);
        }
      }
      for (; r < g.rows; ++r) {  // rows left over (batch 1 for action selection)
        Vec acc[kTileVecs];
        for (std::size_t v = 0; v < kTileVecs; ++v) acc[v] = g.start_vec(r, col + v * simd::kLanes);
        for (std::size_t k = 0; k < g.depth; ++k) {
          const float av = g.a[r * g.a_row + k * g.a_k];
          const float* bk = g.b + k * g.ldb + col;
          for (std::size_t v = 0; v < kTileVecs; ++v) acc[v] = acc[v] + simd::load(bk + v * simd::kLanes) * av;
        }
        for (std::size_t v = 0; v < kTileVecs; ++v) g.store_vec(r, col + v * simd::kLanes, acc[v]);
      }
    }
  }
  // Columns left over (odd widths; everything on targets without vectors):
  // one chain at a time, in the same order.
  for (; col < g.cols; ++col) {
    for (std::size_t r = 0; r < g.rows; ++r) g.c[r * g.c_row + col * g.c_col] = g.one_chain(r, col);
  }
}

// A layer with fewer outputs than a tile (the 3 Q-values) would run one
// scalar chain per output; with enough rows it is faster to let the lanes
// run over rows (samples) instead, which needs the other operand transposed.
bool narrow(std::size_t cols, std::size_t rows) {
  return simd::kEnabled && cols < kTileCols && rows >= kTileCols;
}

// dst[c * rows + r] = src[r * cols + c]. Copied in 4x4 blocks: a column of
// a 128-wide matrix written one float at a time strides 512 bytes, so
// every store lands in the same few cache sets; blocks keep four
// neighbouring floats per store and the shuffles in registers.
void transpose(const float* __restrict src, std::size_t rows, std::size_t cols, float* __restrict dst) {
  std::size_t r = 0;
  if (simd::kHasShuffle4) {
    for (; r + 4 <= rows; r += 4) {
      std::size_t c = 0;
      for (; c + 4 <= cols; c += 4) simd::transpose4x4(src + r * cols + c, cols, dst + c * rows + r, rows);
      for (; c < cols; ++c) {
        for (std::size_t i = 0; i < 4; ++i) dst[c * rows + r + i] = src[(r + i) * cols + c];
      }
    }
  }
  for (; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) dst[c * rows + r] = src[r * cols + c];
  }
}

// e[k] = e[k] * act'(h[k]) with the activation chosen once, outside the
// loop, so each case is a plain loop the compiler vectorises. The products
// are the ones derivative_from_output gives (e * 1, e * 0, e * 0.01,
// e * (1 - h*h)), so the bits equal the reference's.
void scale_by_derivative(Activation act, const float* __restrict h, float* __restrict e, std::size_t count) {
  switch (act) {
    case Activation::kRelu:
      for (std::size_t k = 0; k < count; ++k) e[k] = e[k] * (h[k] > 0.0f ? 1.0f : 0.0f);
      return;
    case Activation::kLeakyRelu:
      for (std::size_t k = 0; k < count; ++k) e[k] = e[k] * (h[k] > 0.0f ? 1.0f : 0.01f);
      return;
    case Activation::kTanh:
      for (std::size_t k = 0; k < count; ++k) e[k] = e[k] * (1.0f - h[k] * h[k]);
      return;
  }
}


}  // namespace

void dense_forward(const float* __restrict w, const float* __restrict b, const float* __restrict x,
                   float* __restrict z, std::size_t batch, std::size_t n_in, std::size_t n_out,
                   float* __restrict scratch) {
  if (scratch != nullptr && narrow(n_out, batch)) {
    // z[n][j] as chains over rows j with the lanes on samples n:
    // xt[i][n] = x[n][i], then z[n][j] = b[j] + sum_i w[i][j] * xt[i][n].
    transpose(x, batch, n_in, scratch);
    run_chains(Chains{w, 1, n_out, scratch, batch, b, true, z, 1, n_out, n_out, batch, n_in});
    return;
  }
  run_chains(Chains{x, n_in, 1, w, n_out, b, false, z, n_out, 1, batch, n_out, n_in});
}

void activate(Activation act, float* z, std::size_t count) { ref::activate(act, z, count); }

void dense_grad(const float* __restrict x, const float* __restrict d, float* __restrict gw,
                float* __restrict gb, std::size_t batch, std::size_t n_in, std::size_t n_out) {
  if (narrow(n_out, n_in)) {
    // gW[i][j] = 0 + sum_n d[n][j] * x[n][i] with the lanes on inputs i.
    run_chains(Chains{d, 1, n_out, x, n_in, nullptr, false, gw, 1, n_out, n_out, n_in, batch});
  } else {
    // gW[i][j] = 0 + sum_n x[n][i] * d[n][j]: rows i, depth n.
    run_chains(Chains{x, 1, n_in, d, n_out, nullptr, false, gw, n_out, 1, n_in, n_out, batch});
  }
  for (std::size_t j = 0; j < n_out; ++j) gb[j] = 0.0f;
  for (std::size_t n = 0; n < batch; ++n) {
    const float* __restrict dn = d + n * n_out;
    for (std::size_t j = 0; j < n_out; ++j) gb[j] = gb[j] + dn[j];
  }
}

void dense_backprop(const float* __restrict w, const float* __restrict d, const float* __restrict h_prev,
                    Activation act, float* __restrict e_prev, float* __restrict wt, std::size_t batch,
                    std::size_t n_in, std::size_t n_out) {
  // Transposed weights make each error's chain (over outputs j) run across
  // contiguous memory for neighbouring inputs i: WT[j][i] = W[i][j].
  transpose(w, n_in, n_out, wt);
  run_chains(Chains{d, n_out, 1, wt, n_in, nullptr, false, e_prev, n_in, 1, batch, n_in, n_out});
  scale_by_derivative(act, h_prev, e_prev, batch * n_in);
}

void sgd_clipped(float* __restrict params, const float* __restrict grads, std::size_t count,
                 float learning_rate, float clip) {
  ref::sgd_clipped(params, grads, count, learning_rate, clip);
}

}  // namespace kernels
}  // namespace nasdqn
