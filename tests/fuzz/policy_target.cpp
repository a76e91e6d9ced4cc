#include "policy_target.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "nasdqn/crc32.h"
#include "nasdqn/policy.h"

namespace nasdqn_fuzz {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Runs an accepted policy: every call of the run phase, on observations
// near and far from upright (policy.h: it cannot fail), of the size its
// plant gives (the rows hold the most any plant takes), and two greedy
// episodes of its own plant; another plant's evaluation is refused, and a
// plant outside the library's always is (nothing can simulate it).
void use(nasdqn::Policy& policy) {
  const float observations[][nasdqn::kMaxObservationSize] = {
      {1.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 8.0f}, {0.6f, -0.8f, -8.0f, 0.1f}};
  for (const auto& o : observations) {
    float q[nasdqn::kMaxActionCount];
    const std::uint32_t a = nasdqn::policy_q_values(policy, o, q);
    if (a >= policy.net.arch.outputs || nasdqn::policy_act(policy, o) != a) std::abort();
  }
  nasdqn::PlantConfig plant;
  plant.kind = policy.plant;
  plant.pendulum.horizon = 6;
  plant.cartpole.horizon = 6;
  nasdqn::Rng rng = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  nasdqn::ReturnStats stats;
  if (!nasdqn::plant_simulated(plant)) {
    if (nasdqn::policy_evaluate(policy, plant, rng, 2, &stats).code != nasdqn::StatusCode::kInvalidArgument) std::abort();
    if (policy.safe_action >= policy.net.arch.outputs) std::abort();
    return;
  }
  if (!nasdqn::policy_evaluate(policy, plant, rng, 2, &stats).ok() || stats.count != 2) std::abort();
  plant.kind = policy.plant == nasdqn::PlantKind::kPendulum ? nasdqn::PlantKind::kCartPole : nasdqn::PlantKind::kPendulum;
  if (nasdqn::policy_evaluate(policy, plant, rng, 2, &stats).ok()) std::abort();
}

void try_load(const Bytes& blob) {
  nasdqn::ArchConfig arch;
  const bool arch_ok = nasdqn::policy_blob_arch(blob.data(), blob.size(), &arch).ok();
  // Sized the way load_policy_file sizes it (policy_file.cpp).
  std::vector<float> storage(arch_ok ? nasdqn::policy_storage_bytes(arch) / sizeof(float) : 8);
  const std::size_t storage_bytes = storage.size() * sizeof(float);
  nasdqn::Policy policy;
  const bool loaded =
      nasdqn::policy_init_from_blob(&policy, blob.data(), blob.size(), storage.data(), storage_bytes).ok();
  if (loaded != arch_ok) std::abort();  // one format, one verdict
  if (!loaded) return;
  nasdqn::Policy untouched;
  if (nasdqn::policy_init_from_blob(&untouched, blob.data(), blob.size(), storage.data(), storage_bytes - 4).ok() ||
      untouched.net.params != nullptr) {
    std::abort();
  }
  // Every byte was checked, so the network saved again is the same blob.
  Bytes again(nasdqn::policy_blob_size(policy.net.arch));
  std::size_t written = 0;
  if (!nasdqn::policy_save(policy, again.data(), again.size(), &written).ok() || again != blob) std::abort();
  use(policy);
}

Bytes blob_of(const nasdqn::ArchConfig& arch, std::uint64_t seed, const nasdqn::PlantConfig& plant = {}) {
  std::vector<float> params(nasdqn::param_count(arch));
  nasdqn::Rng rng = nasdqn::rng_from_seed(seed);
  for (float& p : params) p = 0.5f * nasdqn::rng_normal(rng);
  nasdqn::MlpView net;
  net.arch = arch;
  net.params = params.data();
  Bytes blob(nasdqn::policy_blob_size(arch));
  std::size_t written = 0;
  if (!nasdqn::policy_blob_save(net, blob.data(), blob.size(), &written, plant).ok()) blob.clear();
  return blob;
}

}  // namespace

void policy_one(const std::uint8_t* data, std::size_t size) {
  Bytes input(data, data + size);
  try_load(input);
  if (size >= 4) {
    const std::uint32_t crc = nasdqn::crc32(input.data(), size - 4);
    for (std::size_t k = 0; k < 4; ++k) input[size - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
    try_load(input);
  }
}

bool write_policy_seeds(const std::string& out_dir, const std::string& fixture_dir, int* count) {
  std::vector<std::pair<std::string, Bytes>> seeds;
  for (const char* name : {"nas-fp-seed1.policy", "nas-fp-seed1-post-update.policy"}) {
    std::ifstream in(fixture_dir + "/policies/" + name, std::ios::binary);
    Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    nasdqn::ArchConfig arch;
    if (!in || !nasdqn::policy_blob_arch(bytes.data(), bytes.size(), &arch).ok()) return false;
    seeds.emplace_back(name, bytes);
  }
  using nasdqn::Activation;
  const nasdqn::ArchConfig shapes[] = {{1, 1, Activation::kRelu}, {1, 3, Activation::kTanh},
                                       {2, 5, Activation::kLeakyRelu}, {3, 4, Activation::kRelu}};
  std::uint64_t seed = 1;
  for (const nasdqn::ArchConfig& a : shapes) {
    Bytes blob = blob_of(a, seed++);
    if (blob.empty()) return false;
    seeds.emplace_back("blob-" + std::to_string(a.layers) + "x" + std::to_string(a.units) + "-" +
                           nasdqn::activation_name(a.activation),
                       blob);
  }
  {
    // A CartPole network: another plant, another size, unbounded components.
    nasdqn::PlantConfig cartpole;
    cartpole.kind = nasdqn::PlantKind::kCartPole;
    Bytes blob = blob_of(nasdqn::arch_for_sizes({2, 5, Activation::kRelu}, 4, 2), seed++, cartpole);
    if (blob.empty()) return false;
    seeds.emplace_back("blob-cartpole-2x5-relu", blob);
  }
  {
    // A plant outside the library: its own sizes, box and safe action.
    nasdqn::PlantConfig external;
    external.kind = nasdqn::PlantKind::kExternal;
    external.external.observation_size = 2;
    external.external.action_count = 3;
    external.external.low[1] = -5.0f;
    external.external.high[1] = 5.0f;
    external.external.probe_low[1] = -1.0f;
    external.external.probe_high[1] = 1.0f;
    external.external.safe_action = 2;
    Bytes blob = blob_of(nasdqn::arch_for_sizes({1, 3, Activation::kTanh}, 2, 3), seed++, external);
    if (blob.empty()) return false;
    seeds.emplace_back("blob-external-1x3-tanh", blob);
  }
  for (const auto& s : seeds) {
    std::ofstream(out_dir + "/seed-" + s.first, std::ios::binary)
        .write(reinterpret_cast<const char*>(s.second.data()), static_cast<std::streamsize>(s.second.size()));
  }
  *count = static_cast<int>(seeds.size());
  return true;
}

}  // namespace nasdqn_fuzz
