// MLP: layout, initialisation statistics, forward against an independent
// loop, and backprop against central finite differences for every
// activation and depth.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <cstring>
#include <vector>

#include "kernels.h"
#include "nasdqn/dmath.h"
#include "nasdqn/mlp.h"

using namespace nasdqn;

namespace {
std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double act_d(Activation a, double z) {
  switch (a) {
    case Activation::kRelu: return z > 0 ? z : 0;
    case Activation::kLeakyRelu: return z > 0 ? z : 0.01 * z;
    case Activation::kTanh: return std::tanh(z);
  }
  return 0;
}

// Independent double-precision forward pass for one sample.
void forward_double(const ArchConfig& a, const std::vector<double>& p, const double* x, double* q) {
  std::vector<double> in(x, x + 3), out;
  for (std::size_t l = 0; l <= a.layers; ++l) {
    const std::size_t n_in = layer_inputs(a, l), n_out = layer_outputs(a, l);
    const double* w = p.data() + layer_param_offset(a, l);
    out.assign(n_out, 0.0);
    for (std::size_t j = 0; j < n_out; ++j) {
      double z = w[n_in * n_out + j];
      for (std::size_t i = 0; i < n_in; ++i) z += in[i] * w[i * n_out + j];
      out[j] = l == a.layers ? z : act_d(a.activation, z);
    }
    in = out;
  }
  for (int k = 0; k < 3; ++k) q[k] = in[static_cast<std::size_t>(k)];
}

double huber(double e) { return std::fabs(e) <= 1 ? 0.5 * e * e : std::fabs(e) - 0.5; }

// J(w) = 1/N sum_n huber(y_n - Q(s_n, a_n)).
double loss_double(const ArchConfig& a, const std::vector<double>& p, const float* x, const int* act,
                   const double* y, int batch) {
  double total = 0;
  for (int n = 0; n < batch; ++n) {
    double xd[3] = {x[n * 3], x[n * 3 + 1], x[n * 3 + 2]};
    double q[3];
    forward_double(a, p, xd, q);
    total += huber(y[n] - q[act[n]]);
  }
  return total / batch;
}
}  // namespace

TEST_CASE("parameter counts and offsets follow the flat layout") {
  const ArchConfig small{2, 32, Activation::kRelu};
  CHECK(param_count(small) == (3 * 32 + 32) + (32 * 32 + 32) + (32 * 3 + 3));
  const ArchConfig large{4, 128, Activation::kRelu};
  CHECK(param_count(large) == 50435u);
  CHECK(layer_param_offset(large, 1) == 3u * 128u + 128u);
  static_assert(param_count(ArchConfig{3, 64, Activation::kTanh}) == 8771, "3x64 has 8771 parameters");
}

TEST_CASE("initialisation: zero biases, He / Glorot variances") {
  for (Activation act : {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu}) {
    const ArchConfig a{2, 128, act};
    std::vector<float> p(param_count(a));
    Rng rng = rng_from_seed(3);
    mlp_init(MlpView{a, p.data()}, rng);
    for (std::size_t l = 0; l <= a.layers; ++l) {
      const std::size_t n_in = layer_inputs(a, l), n_out = layer_outputs(a, l);
      const float* w = p.data() + layer_param_offset(a, l);
      double s = 0, ss = 0;
      for (std::size_t k = 0; k < n_in * n_out; ++k) {
        s += w[k];
        ss += double(w[k]) * w[k];
      }
      const double var = ss / double(n_in * n_out);
      const double expected = act == Activation::kTanh ? 2.0 / double(n_in + n_out) : 2.0 / double(n_in);
      CHECK(mlp_init_stddev(a, l) == doctest::Approx(std::sqrt(expected)).epsilon(1e-6));
      if (n_in * n_out >= 4096) {
        CHECK(var == doctest::Approx(expected).epsilon(0.1));
        // Zero mean: within 5 standard errors.
        CHECK(std::fabs(s / double(n_in * n_out)) < 5.0 * std::sqrt(expected / double(n_in * n_out)));
      }
      for (std::size_t j = 0; j < n_out; ++j) CHECK(w[n_in * n_out + j] == 0.0f);
    }
  }
}

TEST_CASE("batched forward equals an independent loop in the documented order, bit for bit") {
  for (Activation act : {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu}) {
    const ArchConfig a{3, 17, act};
    std::vector<float> p(param_count(a));
    Rng rng = rng_from_seed(5);
    mlp_init(MlpView{a, p.data()}, rng);
    for (std::size_t l = 0; l <= a.layers; ++l) {  // non-zero biases too
      float* b = p.data() + layer_param_offset(a, l) + layer_inputs(a, l) * layer_outputs(a, l);
      for (std::size_t j = 0; j < layer_outputs(a, l); ++j) b[j] = rng_uniform(rng, -0.5f, 0.5f);
    }
    const std::uint32_t batch = 5;
    std::vector<float> x(batch * 3);
    for (float& v : x) v = rng_uniform(rng, -2.0f, 2.0f);
    std::vector<float> sa(batch * 17), sb(batch * 17), q(batch * 3);
    mlp_forward(MlpView{a, p.data()}, x.data(), batch, sa.data(), sb.data(), q.data());
    std::vector<float> h0(batch * 17), h1(batch * 17), h2(batch * 17), qk(batch * 3);
    float* hidden[] = {h0.data(), h1.data(), h2.data()};
    mlp_forward_keep(MlpView{a, p.data()}, x.data(), batch, hidden, qk.data(), sa.data());
    for (std::uint32_t n = 0; n < batch; ++n) {
      std::vector<float> in(x.begin() + n * 3, x.begin() + n * 3 + 3), out;
      for (std::size_t l = 0; l <= a.layers; ++l) {
        const std::size_t n_in = layer_inputs(a, l), n_out = layer_outputs(a, l);
        const float* w = p.data() + layer_param_offset(a, l);
        out.assign(n_out, 0.0f);
        for (std::size_t j = 0; j < n_out; ++j) {
          float z = w[n_in * n_out + j];
          for (std::size_t i = 0; i < n_in; ++i) z = z + in[i] * w[i * n_out + j];
          if (l < a.layers) {
            z = act == Activation::kRelu ? (z > 0.0f ? z : 0.0f)
                : act == Activation::kTanh ? dmath::tanh(z) : (z > 0.0f ? z : 0.01f * z);
          }
          out[j] = z;
        }
        in = out;
      }
      for (int k = 0; k < 3; ++k) {
        CHECK(bits(q[n * 3 + static_cast<std::uint32_t>(k)]) == bits(in[static_cast<std::size_t>(k)]));
        CHECK(bits(qk[n * 3 + static_cast<std::uint32_t>(k)]) == bits(in[static_cast<std::size_t>(k)]));
      }
    }
  }
}

TEST_CASE("backprop matches central finite differences for every activation and depth") {
  const std::uint32_t batch = 4;
  for (Activation act : {Activation::kRelu, Activation::kTanh, Activation::kLeakyRelu}) {
    for (std::uint16_t layers = 1; layers <= 4; ++layers) {
      CAPTURE(static_cast<int>(act));
      CAPTURE(layers);
      const ArchConfig a{layers, 6, act};
      const std::size_t np = param_count(a);
      std::vector<float> p(np);
      Rng rng = rng_from_seed(100u + layers);
      mlp_init(MlpView{a, p.data()}, rng);
      for (std::size_t k = 0; k < np; ++k) p[k] = p[k] + rng_uniform(rng, -0.05f, 0.05f);
      std::vector<float> x(batch * 3);
      for (float& v : x) v = rng_uniform(rng, -1.0f, 1.0f);
      const int actions[batch] = {0, 2, 1, 2};
      // Targets chosen so that two residuals fall inside the Huber band and
      // two outside it (clipped to +-1).
      std::vector<float> hbuf(layers * batch * 6), q(batch * 3);
      float* hidden[8];
      for (std::uint16_t l = 0; l < layers; ++l) hidden[l] = hbuf.data() + l * batch * 6;
      mlp_forward_keep(MlpView{a, p.data()}, x.data(), batch, hidden, q.data(), nullptr);
      double y[batch];
      const double offsets[batch] = {0.3, -0.4, 2.5, -3.0};
      for (std::uint32_t n = 0; n < batch; ++n) y[n] = q[n * 3 + static_cast<std::uint32_t>(actions[n])] + offsets[n];

      std::vector<float> dq(batch * 3, 0.0f);
      for (std::uint32_t n = 0; n < batch; ++n) {
        const std::uint32_t idx = n * 3 + static_cast<std::uint32_t>(actions[n]);
        double e = y[n] - q[idx];
        e = e > 1 ? 1 : (e < -1 ? -1 : e);
        dq[idx] = static_cast<float>(-e) / static_cast<float>(batch);
      }
      std::vector<float> grads(np), da(batch * 6), db(batch * 6), wt(np);
      mlp_backward(MlpView{a, p.data()}, x.data(), batch, hidden, dq.data(), grads.data(), da.data(), db.data(), wt.data());

      std::vector<double> pd(p.begin(), p.end());
      const double h = 1e-6;
      double worst = 0;
      for (std::size_t k = 0; k < np; ++k) {
        const double keep = pd[k];
        pd[k] = keep + h;
        const double up = loss_double(a, pd, x.data(), actions, y, batch);
        pd[k] = keep - h;
        const double down = loss_double(a, pd, x.data(), actions, y, batch);
        pd[k] = keep;
        const double numeric = (up - down) / (2 * h);
        const double err = std::fabs(numeric - grads[k]) / (1e-3 + std::fabs(numeric));
        worst = err > worst ? err : worst;
      }
      CHECK(worst < 2e-3);
    }
  }
}

TEST_CASE("SGD step clips every gradient element to [-C, C]") {
  const ArchConfig a{1, 1, Activation::kRelu};
  std::vector<float> p(param_count(a), 1.0f), g(param_count(a));
  const float grads[] = {5.0f, -5.0f, 0.5f, -0.25f, 1.0f, -1.0f, 2.0f, 0.0f, 3.0f, -3.0f};
  REQUIRE(param_count(a) == sizeof grads / sizeof grads[0]);
  for (std::size_t k = 0; k < g.size(); ++k) g[k] = grads[k];
  mlp_sgd_step(MlpView{a, p.data()}, g.data(), 0.5f, 1.0f);
  for (std::size_t k = 0; k < g.size(); ++k) {
    const float clipped = grads[k] > 1.0f ? 1.0f : (grads[k] < -1.0f ? -1.0f : grads[k]);
    CHECK(p[k] == 1.0f - 0.5f * clipped);
  }
}

TEST_CASE("argmax breaks ties to the lowest index") {
  const float a[] = {1.0f, 1.0f, 0.0f};
  const float b[] = {0.0f, 2.0f, 2.0f};
  const float c[] = {-1.0f, -2.0f, 3.0f};
  CHECK(argmax_action(a, 3) == 0u);
  CHECK(argmax_action(b, 3) == 1u);
  CHECK(argmax_action(c, 3) == 2u);
}
