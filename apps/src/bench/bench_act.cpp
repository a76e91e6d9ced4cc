#include "bench/bench_act.h"

#include <cstdio>
#include <vector>

#include "host/host.h"
#include "nasdqn/policy.h"

namespace nasdqn_app {
namespace {

struct ActRow {
  nasdqn::ArchConfig arch;
  std::size_t weights = 0;
  double ns_per_act = 0;
};

// One greedy action per call over a ring of 64 observations near upright
// (the states a balancing controller sees), weights from mlp_init: the
// cost does not depend on the values, only on the shape.
ActRow time_shape(const nasdqn::ArchConfig& arch, double seconds) {
  ActRow row;
  row.arch = arch;
  row.weights = nasdqn::param_count(arch);
  std::vector<float> params(row.weights), scratch(nasdqn::policy_scratch_bytes(arch) / sizeof(float));
  nasdqn::Rng rng = nasdqn::rng_from_seed(1);
  nasdqn::mlp_init(nasdqn::MlpView{arch, params.data()}, rng);
  nasdqn::Policy policy;
  if (!nasdqn::policy_init(&policy, arch, params.data(), params.size(), scratch.data(),
                           scratch.size() * sizeof(float))
           .ok()) {
    return row;
  }
  constexpr int kRing = 64;
  float obs[kRing * 3];
  for (int k = 0; k < kRing; ++k) {
    nasdqn::PendulumState s;
    s.theta = nasdqn::rng_uniform(rng, -0.5f, 0.5f);
    s.omega = nasdqn::rng_uniform(rng, -1.0f, 1.0f);
    nasdqn::pendulum_observe(s, obs + 3 * k);
  }
  volatile std::uint32_t sink = 0;
  for (int k = 0; k < 1000; ++k) sink = sink + nasdqn::policy_act(policy, obs + 3 * (k % kRing));
  std::uint64_t calls = 0;
  const double start = nasdqn_host::monotonic_seconds();
  double now = start;
  do {
    for (int k = 0; k < 256; ++k) sink = sink + nasdqn::policy_act(policy, obs + 3 * (k % kRing));
    calls += 256;
    now = nasdqn_host::monotonic_seconds();
  } while (now - start < seconds);
  row.ns_per_act = (now - start) * 1e9 / static_cast<double>(calls);
  return row;
}

}  // namespace

void bench_act(double seconds, bool json, const std::vector<nasdqn::ArchConfig>& shapes) {
  std::vector<ActRow> rows;
  for (const nasdqn::ArchConfig& arch : shapes) rows.push_back(time_shape(arch, seconds));
  if (json) {
    std::printf("[\n");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const ActRow& r = rows[k];
      std::printf("  {\"layers\": %u, \"units\": %u, \"activation\": \"%s\", \"weights\": %zu, \"ns_per_act\": %.1f, "
                  "\"acts_per_s\": %.0f}%s\n",
                  r.arch.layers, r.arch.units, nasdqn::activation_name(r.arch.activation), r.weights, r.ns_per_act, 1e9 / r.ns_per_act,
                  k + 1 < rows.size() ? "," : "");
    }
    std::printf("]\n");
  } else {
    std::printf("Activation: %s\n\n| shape | weights | ns per act | acts/s |\n|---|---:|---:|---:|\n",
                nasdqn::activation_name(shapes.empty() ? nasdqn::Activation::kRelu : shapes[0].activation));
    for (const ActRow& r : rows) {
      std::printf("| %ux%u | %zu | %.0f | %.0f |\n", r.arch.layers, r.arch.units, r.weights, r.ns_per_act,
                  1e9 / r.ns_per_act);
    }
  }
}

}  // namespace nasdqn_app
