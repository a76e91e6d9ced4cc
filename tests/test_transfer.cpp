// Weight transfer on a switch (Algorithm 1, line 25) for all 27 x 27 pairs.
#include <doctest/doctest.h>

#include <vector>

#include "nasdqn/search_space.h"
#include "nasdqn/trainer.h"

using namespace nasdqn;

namespace {
// Whether parameter (layer l of `to`, row i, col j; j only for biases when
// i == n_in) receives a value from `from`, and which one.
bool copied_from(const ArchConfig& from, const ArchConfig& to, std::size_t l, std::size_t i, std::size_t j,
                 std::size_t* src_offset) {
  std::size_t lf;
  if (l == to.layers) {
    lf = from.layers;  // output layer to output layer
  } else if (l < from.layers) {
    lf = l;            // hidden layer index present in both
  } else {
    return false;
  }
  const std::size_t in_f = layer_inputs(from, lf), out_f = layer_outputs(from, lf);
  const std::size_t in_t = layer_inputs(to, l);
  const bool is_bias = i == in_t;
  if (j >= out_f) return false;
  if (!is_bias && i >= in_f) return false;
  *src_offset = layer_param_offset(from, lf) + (is_bias ? in_f * out_f + j : i * out_f + j);
  return true;
}
}  // namespace

TEST_CASE("all 729 pairs: copied blocks equal the source, the rest equals a fresh init") {
  const SearchSpace space = paper_search_space();
  std::size_t pairs = 0;
  for (std::uint16_t s = 0; s < space.size; ++s) {
    const ArchConfig from = space.configs[s];
    std::vector<float> src(param_count(from));
    Rng src_rng = rng_from_seed(1000u + s);
    mlp_init(MlpView{from, src.data()}, src_rng);
    for (float& v : src) v = v + 0.5f;  // biases non-zero too, so copies show
    for (std::uint16_t d = 0; d < space.size; ++d) {
      const ArchConfig to = space.configs[d];
      std::vector<float> dst(param_count(to)), fresh(param_count(to));
      Rng init = rng_from_seed(5000u + d);
      Rng same = init;
      mlp_init(MlpView{to, dst.data()}, init);
      mlp_init(MlpView{to, fresh.data()}, same);
      transfer_weights(MlpView{from, src.data()}, MlpView{to, dst.data()});
      std::size_t mismatches = 0;
      for (std::size_t l = 0; l <= to.layers; ++l) {
        const std::size_t n_in = layer_inputs(to, l), n_out = layer_outputs(to, l);
        const std::size_t base = layer_param_offset(to, l);
        for (std::size_t i = 0; i <= n_in; ++i) {  // i == n_in: the bias row
          for (std::size_t j = 0; j < n_out; ++j) {
            const std::size_t at = base + (i == n_in ? n_in * n_out + j : i * n_out + j);
            std::size_t from_at = 0;
            const float want = copied_from(from, to, l, i, j, &from_at) ? src[from_at] : fresh[at];
            mismatches += dst[at] == want ? 0u : 1u;
          }
        }
      }
      CHECK(mismatches == 0u);
      ++pairs;
    }
  }
  CHECK(pairs == 729u);
}

TEST_CASE("spot checks by value: grow, shrink and depth change") {
  const ArchConfig small{2, 32, Activation::kRelu};
  const ArchConfig big{3, 64, Activation::kTanh};
  std::vector<float> a(param_count(small)), b(param_count(big), -7.0f);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = static_cast<float>(k);
  transfer_weights(MlpView{small, a.data()}, MlpView{big, b.data()});
  // Layer 0, W[2][31] (input 2, unit 31) is copied; unit 32 is not.
  CHECK(b[2 * 64 + 31] == a[2 * 32 + 31]);
  CHECK(b[2 * 64 + 32] == -7.0f);
  // Layer 1 bias prefix copied.
  const std::size_t b1 = layer_param_offset(big, 1) + 64 * 64;
  CHECK(b[b1 + 31] == a[layer_param_offset(small, 1) + 32 * 32 + 31]);
  CHECK(b[b1 + 32] == -7.0f);
  // Layer 2 of the deeper net has no counterpart: untouched.
  for (std::size_t k = layer_param_offset(big, 2); k < layer_param_offset(big, 3); ++k) REQUIRE(b[k] == -7.0f);
  // Output layer to output layer: W[31][2] copied, W[32][0] not, all 3 biases.
  const std::size_t ob = layer_param_offset(big, 3), os = layer_param_offset(small, 2);
  CHECK(b[ob + 31 * 3 + 2] == a[os + 31 * 3 + 2]);
  CHECK(b[ob + 32 * 3 + 0] == -7.0f);
  for (int j = 0; j < 3; ++j) CHECK(b[ob + 64 * 3 + static_cast<std::size_t>(j)] == a[os + 32 * 3 + static_cast<std::size_t>(j)]);

  // Shrink back: every parameter of the small net comes from the big one
  // except the hidden layer 1 block, which is a 32x32 corner of 64x64.
  std::vector<float> c(param_count(small), -1.0f);
  transfer_weights(MlpView{big, b.data()}, MlpView{small, c.data()});
  CHECK(c[0 * 32 + 7] == b[0 * 64 + 7]);
  CHECK(c[layer_param_offset(small, 1) + 31 * 32 + 31] == b[layer_param_offset(big, 1) + 31 * 64 + 31]);
  CHECK(c[layer_param_offset(small, 2) + 31 * 3 + 1] == b[layer_param_offset(big, 3) + 31 * 3 + 1]);
  for (float v : c) CHECK(v != -1.0f);
}
