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

#include "dmath_lanes.h"
#include "nasdqn/dmath.h"
#include "simd.h"

namespace nasdqn {
namespace kernels {
namespace {

// Tiles of kTileRows rows x kTileVecs vectors of outputs. Per step of k a
// tile loads kTileVecs vectors of B and broadcasts kTileRows values of A
// for kTileRows x kTileVecs multiply-adds, so more rows per loaded vector
// means fewer loads per flop, up to what the register file holds. With the
// 32 registers of AVX-512, 8 x 2 (16 accumulators) was the fastest of
// {4, 6, 8, 10, 12, 14, 16} x {1, 2, 3, 4} on a 2-core AMD EPYC with AVX-512
// (forward 128x128 batch 64: 4 x 2 reached 99 GFLOP/s, 8 x 2 165); with the
// 16 registers of SSE2/AVX, 4 x 2 (8 accumulators) stays the choice: 6 x 2
// and 8 x 1 were slower there. The tile never changes a result, only which
// chains run side by side.
constexpr std::size_t kTileRows = simd::kLanes >= 16 ? 8 : 4;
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

// One tile: Rows x Vecs vectors of outputs starting at (r, col), their
// accumulators in registers for the whole walk over k.
template <std::size_t Rows, std::size_t Vecs>
void run_tile(const Chains& g, std::size_t r, std::size_t col) {
  using simd::Vec;
  Vec acc[Rows][Vecs];
  for (std::size_t i = 0; i < Rows; ++i) {
    for (std::size_t v = 0; v < Vecs; ++v) acc[i][v] = g.start_vec(r + i, col + v * simd::kLanes);
  }
  const float* a = g.a + r * g.a_row;
  const float* bk = g.b + col;
  for (std::size_t k = 0; k < g.depth; ++k) {
    Vec bv[Vecs];
    for (std::size_t v = 0; v < Vecs; ++v) bv[v] = simd::load(bk + v * simd::kLanes);
    for (std::size_t i = 0; i < Rows; ++i) {
      const float av = a[i * g.a_row + k * g.a_k];
      for (std::size_t v = 0; v < Vecs; ++v) acc[i][v] = acc[i][v] + bv[v] * av;
    }
    bk += g.ldb;
  }
  for (std::size_t i = 0; i < Rows; ++i) {
    for (std::size_t v = 0; v < Vecs; ++v) g.store_vec(r + i, col + v * simd::kLanes, acc[i][v]);
  }
}

// Every row of one column block, kTileRows at a time, then the rows left
// over (batch 1 for action selection) one at a time.
template <std::size_t Vecs>
void run_column_block(const Chains& g, std::size_t col) {
  std::size_t r = 0;
  for (; r + kTileRows <= g.rows; r += kTileRows) run_tile<kTileRows, Vecs>(g, r, col);
  for (; r < g.rows; ++r) run_tile<1, Vecs>(g, r, col);
}

void run_chains(const Chains& g) {
  std::size_t col = 0;
  if (simd::kEnabled) {
    for (; col + kTileVecs * simd::kLanes <= g.cols; col += kTileVecs * simd::kLanes) {
      run_column_block<kTileVecs>(g, col);
    }
    for (; col + simd::kLanes <= g.cols; col += simd::kLanes) run_column_block<1>(g, col);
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

// dst[c * rows + r] = src[r * cols + c], in 4x4 register blocks grouped
// into 16x16 squares. Whole columns at a time stride 512 bytes for a
// 128-wide matrix, so every access of a column lands in the same few
// cache sets and stores alias later loads; a 16x16 square (1 KiB each
// way) stays in L1 while it is turned. Measured on a 2-core AMD EPYC
// with AVX-512 for 128x128: 0.54 ns per float for whole rows of 4x4 blocks,
// 0.09 ns in squares.
void transpose(const float* __restrict src, std::size_t rows, std::size_t cols, float* __restrict dst) {
  constexpr std::size_t kSquare = 16;
  const std::size_t rows4 = simd::kHasShuffle4 ? rows / 4 * 4 : 0;
  const std::size_t cols4 = simd::kHasShuffle4 ? cols / 4 * 4 : 0;
  for (std::size_t r0 = 0; r0 < rows4; r0 += kSquare) {
    const std::size_t r_end = r0 + kSquare < rows4 ? r0 + kSquare : rows4;
    for (std::size_t c0 = 0; c0 < cols4; c0 += kSquare) {
      const std::size_t c_end = c0 + kSquare < cols4 ? c0 + kSquare : cols4;
      for (std::size_t c = c0; c < c_end; c += 4) {
        for (std::size_t r = r0; r < r_end; r += 4) simd::transpose4x4(src + r * cols + c, cols, dst + c * rows + r, rows);
      }
    }
  }
  // The edges the 4x4 blocks leave: the last cols % 4 columns of the
  // blocked rows, then the last rows % 4 rows whole (everything when the
  // target has no shuffles).
  for (std::size_t r = 0; r < rows4; ++r) {
    for (std::size_t c = cols4; c < cols; ++c) dst[c * rows + r] = src[r * cols + c];
  }
  for (std::size_t r = rows4; r < rows; ++r) {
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
  // An out-of-range value (validation keeps it out): whatever the shared
  // definition says, as the reference does.
  for (std::size_t k = 0; k < count; ++k) e[k] = e[k] * derivative_from_output(act, h[k]);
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

// ReLU and leaky ReLU vectorise as written in the reference; tanh runs on
// whole vectors through dmath_lanes (the scalar dmath::tanh is a call with
// branches per value).
void activate(Activation act, float* z, std::size_t count) {
  if (act == Activation::kTanh) {
    dmath::tanh_array(z, count);
  } else {
    ref::activate(act, z, count);
  }
}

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
