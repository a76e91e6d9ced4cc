// The kernels the library runs must equal the plain reference kernels bit
// for bit: random shapes (odd sizes, tile remainders), batch 1 and 64, every
// activation, including signed zeros and extreme values.
#include <doctest/doctest.h>

#include <cstdint>
#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "kernels.h"
#include "nasdqn/mlp.h"
#include "nasdqn/rng.h"

using namespace nasdqn;

namespace {
std::vector<float> random_vector(Rng& rng, std::size_t n, float scale) {
  std::vector<float> v(n);
  for (float& x : v) {
    x = rng_uniform(rng, -scale, scale);
    const std::uint32_t pick = rng_below(rng, 50);
    if (pick == 0) x = 0.0f;
    if (pick == 1) x = -0.0f;  // signed zeros must survive identically
  }
  return v;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

struct Shape {
  std::size_t batch, n_in, n_out;
};
}  // namespace

TEST_CASE("fast kernels equal the reference kernels bit for bit on random shapes") {
  Rng rng = rng_from_seed(2026);
  std::vector<Shape> shapes = {{1, 3, 32},  {64, 3, 128}, {64, 128, 128}, {64, 128, 3}, {64, 64, 3}, {17, 40, 3}, {33, 7, 2},
                               {1, 64, 3},  {64, 64, 64}, {7, 33, 17},    {5, 1, 1},
                               {64, 31, 47}, {3, 129, 65}, {1, 128, 128}, {64, 32, 3}};
  for (int k = 0; k < 40; ++k) {
    shapes.push_back({1 + rng_below(rng, 70), 1 + rng_below(rng, 140), 1 + rng_below(rng, 140)});
  }
  for (const Shape& s : shapes) {
    CAPTURE(s.batch);
    CAPTURE(s.n_in);
    CAPTURE(s.n_out);
    const std::vector<float> w = random_vector(rng, s.n_in * s.n_out, 0.5f);
    const std::vector<float> b = random_vector(rng, s.n_out, 0.1f);
    const std::vector<float> x = random_vector(rng, s.batch * s.n_in, 2.0f);
    const std::vector<float> d = random_vector(rng, s.batch * s.n_out, 0.05f);

    std::vector<float> z_ref(s.batch * s.n_out), z_fast(s.batch * s.n_out, 99.0f), scratch(s.batch * s.n_in);
    kernels::ref::dense_forward(w.data(), b.data(), x.data(), z_ref.data(), s.batch, s.n_in, s.n_out);
    kernels::dense_forward(w.data(), b.data(), x.data(), z_fast.data(), s.batch, s.n_in, s.n_out, scratch.data());
    CHECK(same_bits(z_ref, z_fast));
    std::fill(z_fast.begin(), z_fast.end(), 99.0f);  // without scratch: the other path
    kernels::dense_forward(w.data(), b.data(), x.data(), z_fast.data(), s.batch, s.n_in, s.n_out, nullptr);
    CHECK(same_bits(z_ref, z_fast));

    std::vector<float> gw_ref(w.size()), gb_ref(b.size()), gw_fast(w.size(), 7.0f), gb_fast(b.size(), 7.0f);
    kernels::ref::dense_grad(x.data(), d.data(), gw_ref.data(), gb_ref.data(), s.batch, s.n_in, s.n_out);
    kernels::dense_grad(x.data(), d.data(), gw_fast.data(), gb_fast.data(), s.batch, s.n_in, s.n_out);
    CHECK(same_bits(gw_ref, gw_fast));
    CHECK(same_bits(gb_ref, gb_fast));

    for (Activation act : {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu}) {
      std::vector<float> h = random_vector(rng, s.batch * s.n_in, 1.5f);
      kernels::ref::activate(act, h.data(), h.size());
      std::vector<float> h2 = h;
      std::vector<float> e_ref(h.size()), e_fast(h.size(), 5.0f), wt(w.size());
      kernels::ref::dense_backprop(w.data(), d.data(), h.data(), act, e_ref.data(), s.batch, s.n_in, s.n_out);
      kernels::dense_backprop(w.data(), d.data(), h.data(), act, e_fast.data(), wt.data(), s.batch, s.n_in, s.n_out);
      CHECK(same_bits(e_ref, e_fast));
      // activate: the library's entry point against the reference loop.
      kernels::activate(act, h2.data(), h2.size());
      std::vector<float> h3 = h;
      kernels::ref::activate(act, h3.data(), h3.size());
      CHECK(same_bits(h2, h3));
    }

    std::vector<float> p_ref = w, p_fast = w;
    const std::vector<float> g = random_vector(rng, w.size(), 3.0f);
    kernels::ref::sgd_clipped(p_ref.data(), g.data(), g.size(), 1e-3f, 1.0f);
    kernels::sgd_clipped(p_fast.data(), g.data(), g.size(), 1e-3f, 1.0f);
    CHECK(same_bits(p_ref, p_fast));
  }
}

namespace {
// A whole forward pass through the reference kernels, for comparison.
void reference_forward(const ArchConfig& a, const float* params, const float* x, std::size_t batch, float* q) {
  std::vector<float> in(x, x + batch * 3), out;
  for (std::size_t l = 0; l <= a.layers; ++l) {
    const std::size_t n_in = layer_inputs(a, l), n_out = layer_outputs(a, l);
    const float* w = params + layer_param_offset(a, l);
    out.assign(batch * n_out, 0.0f);
    kernels::ref::dense_forward(w, w + n_in * n_out, in.data(), out.data(), batch, n_in, n_out);
    if (l < a.layers) kernels::ref::activate(a.activation, out.data(), out.size());
    in = out;
  }
  std::copy(in.begin(), in.end(), q);
}
}  // namespace

TEST_CASE("whole networks: mlp_forward and mlp_forward_keep equal the reference kernels for every depth and batch") {
  Rng rng = rng_from_seed(77);
  for (std::uint16_t layers = 1; layers <= 4; ++layers) {
    // Widths below a tile (3, 4, 8, 16 depending on the build's vector
    // width) take the narrow kernel in hidden layers too.
    for (std::uint16_t units : {std::uint16_t{3}, std::uint16_t{4}, std::uint16_t{8}, std::uint16_t{16},
                                std::uint16_t{32}, std::uint16_t{128}}) {
      for (std::size_t batch : {std::size_t{1}, std::size_t{8}, std::size_t{33}, std::size_t{64}}) {
        CAPTURE(layers);
        CAPTURE(units);
        CAPTURE(batch);
        const ArchConfig a{layers, units, Activation::kTanh};
        std::vector<float> p(param_count(a));
        mlp_init(MlpView{a, p.data()}, rng);
        const std::vector<float> x = random_vector(rng, batch * 3, 1.0f);
        std::vector<float> want(batch * 3), q(batch * 3), qk(batch * 3);
        reference_forward(a, p.data(), x.data(), batch, want.data());
        std::vector<float> sa(batch * units), sb(batch * units), hbuf(layers * batch * units);
        mlp_forward(MlpView{a, p.data()}, x.data(), static_cast<std::uint32_t>(batch), sa.data(), sb.data(), q.data());
        float* hidden[8];
        for (std::uint16_t l = 0; l < layers; ++l) hidden[l] = hbuf.data() + l * batch * units;
        mlp_forward_keep(MlpView{a, p.data()}, x.data(), static_cast<std::uint32_t>(batch), hidden, qk.data(), sa.data());
        CHECK(same_bits(want, q));
        CHECK(same_bits(want, qk));
      }
    }
  }
}
