// The inference API: Policy Q-values equal the trainer's bit for bit for
// every configuration of the paper's space, blobs round-trip exactly and
// every damaged blob is refused without touching anything, and greedy
// evaluation equals a rollout loop written out here.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/dqn.h"
#include "nasdqn/policy.h"
#include "nasdqn/search_space.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A fixed-architecture run short enough for 27 of them, long enough that
// updates have moved the weights away from their initialisation.
TrainerConfig short_fixed(const ArchConfig& arch) {
  TrainerConfig c;
  c.agent = AgentKind::kFixed;
  c.fixed_arch = arch;
  c.seed = 11;
  c.total_episodes = 3;
  c.interval_episodes = 3;
  c.plant.pendulum.horizon = 20;
  c.dqn.replay_capacity = 64;
  c.dqn.learning_starts = 16;
  c.dqn.batch_size = 8;
  c.dqn.target_sync_steps = 10;
  c.probe_states = 4;
  return c;
}

// Observations near upright, far from it, and the saturation limits.
std::vector<float> probe_observations() {
  std::vector<float> obs;
  Rng rng = rng_from_seed(99);
  for (int k = 0; k < 24; ++k) {
    PendulumState s;
    s.theta = rng_uniform(rng, -3.14159f, 3.14159f);
    s.omega = rng_uniform(rng, -8.0f, 8.0f);
    float o[3];
    pendulum_observe(s, o);
    obs.insert(obs.end(), o, o + 3);
  }
  const float fixed[] = {1, 0, 0, -1, 0, 0, 0, 1, 8, 0, -1, -8, 0.5f, 0.5f, 0};
  obs.insert(obs.end(), fixed, fixed + sizeof fixed / sizeof fixed[0]);
  return obs;
}

std::vector<std::uint8_t> blob_of(const MlpView& net) {
  std::vector<std::uint8_t> blob(policy_blob_size(net.arch));
  std::size_t written = 0;
  REQUIRE(policy_blob_save(net, blob.data(), blob.size(), &written).ok());
  REQUIRE(written == blob.size());
  return blob;
}

struct PolicyBox {
  std::vector<float> storage;  // float-aligned
  Policy policy;
  Status init(const std::vector<std::uint8_t>& blob, std::size_t extra_bytes = 0) {
    ArchConfig arch;
    Status s = policy_blob_arch(blob.data(), blob.size(), &arch);
    if (!s.ok()) return s;
    storage.assign((policy_storage_bytes(arch) + extra_bytes + 3) / 4, 0.0f);
    return policy_init_from_blob(&policy, blob.data(), blob.size(), storage.data(), storage.size() * 4);
  }
};

bool same_policy(const Policy& a, const Policy& b) {
  return a.net.arch == b.net.arch && a.net.params == b.net.params && a.scratch_a == b.scratch_a &&
         a.scratch_b == b.scratch_b;
}

}  // namespace

TEST_CASE("Policy Q-values equal the trainer's online network bit for bit, all 27 paper configurations") {
  const SearchSpace space = paper_search_space();
  REQUIRE(space.size == 27);
  const std::vector<float> obs = probe_observations();
  for (std::uint16_t k = 0; k < space.size; ++k) {
    const ArchConfig arch = space.configs[k];
    char name[24];
    arch_name(arch, name, sizeof name);
    CAPTURE(name);
    TrainerBox box(short_fixed(arch));
    trainer_run(*box, nullptr);
    REQUIRE(box->total_updates > 0);
    REQUIRE(box->online.arch == arch);

    // From a blob (a copy) and over the trainer's own parameters (no copy).
    PolicyBox from_blob;
    REQUIRE(from_blob.init(blob_of(box->online)).ok());
    std::vector<float> scratch(policy_scratch_bytes(arch) / 4);
    Policy over_params;
    REQUIRE(policy_init(&over_params, arch, box->online.params, param_count(arch), scratch.data(),
                        scratch.size() * 4)
                .ok());

    for (std::size_t i = 0; i < obs.size(); i += 3) {
      float q_trainer[3], q_blob[3], q_view[3];
      trainer_q_values(*box, &obs[i], q_trainer);
      const std::uint32_t a_blob = policy_q_values(from_blob.policy, &obs[i], q_blob);
      const std::uint32_t a_view = policy_q_values(over_params, &obs[i], q_view);
      for (int j = 0; j < 3; ++j) {
        CHECK(bits(q_blob[j]) == bits(q_trainer[j]));
        CHECK(bits(q_view[j]) == bits(q_trainer[j]));
      }
      CHECK(a_blob == argmax_action(q_trainer, 3));
      CHECK(a_view == a_blob);
      CHECK(policy_act(from_blob.policy, &obs[i]) == a_blob);
      // The trainer's own greedy choice (epsilon 0 never explores).
      Rng explore = rng_from_seed(5);
      float q_sel[3];
      CHECK(dqn_select_action(box->online, &obs[i], 0.0f, explore, box->work.scratch_a, box->work.scratch_b,
                              q_sel) == a_blob);
    }
  }
}

TEST_CASE("argmax ties go to the lowest index") {
  // A 1x1 network whose output layer is all zeros: Q = bias = (1, 1, 0.5).
  const ArchConfig arch{1, 1, Activation::kRelu};
  REQUIRE(param_count(arch) == 3 + 1 + 3 + 3);
  float params[10] = {0, 0, 0, 0, /* W1 */ 0, 0, 0, /* b1 */ 1, 1, 0.5f};
  float scratch[2];
  Policy p;
  REQUIRE(policy_init(&p, arch, params, 10, scratch, sizeof scratch).ok());
  const float o[3] = {1, 0, 0};
  float q[3];
  CHECK(policy_q_values(p, o, q) == 0);
  CHECK(q[0] == 1.0f);
  CHECK(q[2] == 0.5f);
  params[9] = 1.0f;  // all equal
  CHECK(policy_act(p, o) == 0);
  params[7] = 0.0f;  // (0, 1, 1)
  CHECK(policy_act(p, o) == 1);
}

TEST_CASE("blob round trip: the same bytes, the same network, the stated size") {
  for (const ArchConfig arch : {ArchConfig{1, 4, Activation::kTanh}, ArchConfig{2, 32, Activation::kRelu},
                                ArchConfig{4, 128, Activation::kLeakyRelu}}) {
    std::vector<float> params(param_count(arch));
    const MlpView net{arch, params.data()};
    Rng rng = rng_from_seed(3);
    mlp_init(net, rng);
    for (std::size_t k = 0; k < params.size(); k += 7) params[k] = -0.0f;  // signed zeros survive too
    const std::vector<std::uint8_t> blob = blob_of(net);
    CHECK(blob.size() == 28 + 8 * 3 + 4 * param_count(arch));  // the pendulum's 3-value box
    CHECK(std::memcmp(blob.data(), "NDQNPLCY", 8) == 0);
    CHECK(blob[8] == kPolicyBlobVersion);
    ArchConfig read;
    REQUIRE(policy_blob_arch(blob.data(), blob.size(), &read).ok());
    CHECK(read == arch);
    PolicyBox box;
    REQUIRE(box.init(blob).ok());
    CHECK(box.policy.net.arch == arch);
    for (std::size_t k = 0; k < params.size(); ++k) REQUIRE(bits(box.policy.net.params[k]) == bits(params[k]));
    CHECK(blob_of(box.policy.net) == blob);
    // The scratch follows the parameters inside the storage.
    CHECK(box.policy.scratch_a == box.storage.data() + params.size());
    CHECK(box.policy.scratch_b == box.policy.scratch_a + arch.units);
    CHECK(policy_storage_bytes(arch) == (params.size() + 2u * arch.units) * 4u);
  }
}

TEST_CASE("every truncation and every single-bit flip of a blob is refused, nothing touched") {
  const ArchConfig arch{1, 4, Activation::kTanh};
  std::vector<float> params(param_count(arch));
  Rng rng = rng_from_seed(8);
  mlp_init(MlpView{arch, params.data()}, rng);
  const std::vector<std::uint8_t> blob = blob_of(MlpView{arch, params.data()});

  // A live policy that must survive every refusal unchanged.
  PolicyBox live;
  REQUIRE(live.init(blob).ok());
  const Policy before = live.policy;
  std::vector<float> storage(policy_storage_bytes(arch) / 4 + 8, 12345.0f);
  const std::vector<float> storage_before = storage;

  auto refused = [&](const std::vector<std::uint8_t>& bad) {
    Policy p = before;
    const Status s = policy_init_from_blob(&p, bad.data(), bad.size(), storage.data(), storage.size() * 4);
    ArchConfig a{7, 7, Activation::kRelu};
    const Status s2 = policy_blob_arch(bad.data(), bad.size(), &a);
    return !s.ok() && !s2.ok() && s.code == s2.code && same_policy(p, before) && storage == storage_before &&
           a == ArchConfig{7, 7, Activation::kRelu} && s.message != nullptr && std::strlen(s.message) > 10;
  };

  for (std::size_t n = 0; n < blob.size(); ++n) {
    CAPTURE(n);
    CHECK(refused(std::vector<std::uint8_t>(blob.begin(), blob.begin() + static_cast<std::ptrdiff_t>(n))));
  }
  std::vector<std::uint8_t> longer = blob;
  longer.push_back(0);
  CHECK(refused(longer));
  for (std::size_t byte = 0; byte < blob.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> bad = blob;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      CAPTURE(byte);
      CAPTURE(bit);
      CHECK(refused(bad));
    }
  }
  CHECK(policy_init_from_blob(nullptr, blob.data(), blob.size(), storage.data(), storage.size() * 4).code ==
        StatusCode::kInvalidArgument);
  // The intact blob still loads into the same storage.
  Policy p;
  CHECK(policy_init_from_blob(&p, blob.data(), blob.size(), storage.data(), storage.size() * 4).ok());
}

TEST_CASE("blob refusals name the problem") {
  const ArchConfig arch{2, 3, Activation::kRelu};
  std::vector<float> params(param_count(arch), 0.25f);
  const std::vector<std::uint8_t> blob = blob_of(MlpView{arch, params.data()});
  std::vector<float> storage(policy_storage_bytes(arch) / 4);
  Policy p;
  auto load = [&](const std::vector<std::uint8_t>& b, std::size_t bytes) {
    return policy_init_from_blob(&p, b.data(), b.size(), storage.data(), bytes);
  };
  CHECK(load(blob, storage.size() * 4).ok());
  const Status small = load(blob, storage.size() * 4 - 1);
  CHECK(small.code == StatusCode::kBufferTooSmall);
  // A re-framed blob of another version (CRC fixed up) is a version
  // mismatch; version 1, which predates the plant, by name.
  for (const std::uint8_t version : {1, 3}) {
    std::vector<std::uint8_t> other = blob;
    other[8] = version;
    const std::uint32_t crc = crc32(other.data(), other.size() - 4);
    for (int k = 0; k < 4; ++k) {
      other[other.size() - 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (8 * k));
    }
    const Status s = load(other, storage.size() * 4);
    CHECK(s.code == StatusCode::kVersionMismatch);
    CHECK(std::strstr(s.message, version == 1 ? "version 1 predates the plant" : "reads version 2") != nullptr);
  }
  std::vector<std::uint8_t> crc_bad = blob;
  crc_bad[30] ^= 1;
  CHECK(std::strstr(load(crc_bad, storage.size() * 4).message, "CRC") != nullptr);
  CHECK(std::strstr(load(std::vector<std::uint8_t>(blob.begin(), blob.end() - 1), storage.size() * 4).message,
                    "truncated") != nullptr);
  // Misaligned storage.
  std::vector<float> big(storage.size() + 1);
  CHECK(policy_init_from_blob(&p, blob.data(), blob.size(), reinterpret_cast<std::uint8_t*>(big.data()) + 1,
                              storage.size() * 4)
            .code == StatusCode::kInvalidArgument);
  // Non-finite parameters are neither saved nor accepted from flash.
  params[3] = std::nanf("");
  std::vector<std::uint8_t> out(blob.size());
  std::size_t written = 0;
  CHECK(policy_blob_save(MlpView{arch, params.data()}, out.data(), out.size(), &written).code == StatusCode::kNonFinite);
  CHECK(policy_init(&p, arch, params.data(), params.size(), storage.data(), storage.size() * 4).code ==
        StatusCode::kNonFinite);
  params[3] = 0.0f;
  CHECK(policy_init(&p, arch, params.data(), params.size() - 1, storage.data(), storage.size() * 4).code ==
        StatusCode::kInvalidArgument);
  CHECK(policy_init(&p, arch, params.data(), params.size(), storage.data(), policy_scratch_bytes(arch) - 1).code ==
        StatusCode::kBufferTooSmall);
  CHECK(policy_blob_save(MlpView{arch, params.data()}, out.data(), out.size() - 1, &written).code ==
        StatusCode::kBufferTooSmall);
}

TEST_CASE("policy_evaluate equals a rollout loop written out here, bit for bit") {
  TrainerBox box(short_fixed(ArchConfig{2, 32, Activation::kTanh}));
  trainer_run(*box, nullptr);
  PolicyBox pb;
  REQUIRE(pb.init(blob_of(box->online)).ok());

  PendulumConfig env;
  env.horizon = 50;
  const std::uint32_t episodes = 12;
  Rng rng = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  ReturnStats stats;
  REQUIRE(policy_evaluate(pb.policy, pendulum_plant(env), rng, episodes, &stats).ok());

  // The same thing by hand: the trainer's Q-values, checked pendulum steps,
  // Welford's update written out.
  Rng mine = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  std::uint32_t n = 0;
  float mean = 0, m2 = 0, lo = 0, hi = 0;
  std::vector<float> returns;
  for (std::uint32_t e = 0; e < episodes; ++e) {
    PendulumState s = pendulum_reset(env, mine);
    float o[3];
    pendulum_observe(s, o);
    float g = 0;
    for (std::uint32_t t = 0; t < env.horizon; ++t) {
      float q[3];
      trainer_q_values(*box, o, q);
      PendulumStep st;
      REQUIRE(pendulum_step(env, &s, argmax_action(q, 3), &st).ok());
      g = g + st.reward;
      std::memcpy(o, st.observation, sizeof o);
    }
    CHECK(s.t == env.horizon);
    returns.push_back(g);
    n += 1;
    const float d = g - mean;
    mean = mean + d / static_cast<float>(n);
    m2 = m2 + d * (g - mean);
    lo = n == 1 || g < lo ? g : lo;
    hi = n == 1 || g > hi ? g : hi;
  }
  CHECK(stats.count == episodes);
  CHECK(bits(stats.mean) == bits(mean));
  CHECK(bits(stats.m2) == bits(m2));
  CHECK(bits(stats.min) == bits(lo));
  CHECK(bits(stats.max) == bits(hi));
  CHECK(bits(return_stats_std(stats)) == bits(std::sqrt(m2 / static_cast<float>(n))));
  CHECK(std::memcmp(rng.s, mine.s, sizeof rng.s) == 0);  // the same draws, no more

  // And the statistics mean what they say (double reference).
  double sum = 0, sq = 0;
  for (float g : returns) sum += g;
  const double ref_mean = sum / returns.size();
  for (float g : returns) sq += (g - ref_mean) * (g - ref_mean);
  CHECK(stats.mean == doctest::Approx(ref_mean).epsilon(1e-5));
  CHECK(return_stats_std(stats) == doctest::Approx(std::sqrt(sq / returns.size())).epsilon(1e-3));
  CHECK(stats.min < stats.max);  // 12 different initial states

  // policy_rollout is one episode of it.
  Rng again = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  CHECK(bits(policy_rollout(pb.policy, pendulum_plant(env), plant_reset(pendulum_plant(env), again))) ==
        bits(returns[0]));

  // Refusals draw nothing.
  Rng untouched = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  const Rng copy = untouched;
  CHECK(policy_evaluate(pb.policy, pendulum_plant(env), untouched, 0, &stats).code == StatusCode::kInvalidArgument);
  PendulumConfig bad_env;
  bad_env.horizon = 0;
  CHECK_FALSE(policy_evaluate(pb.policy, pendulum_plant(bad_env), untouched, 3, &stats).ok());
  Policy empty;
  CHECK(policy_evaluate(empty, pendulum_plant(env), untouched, 3, &stats).code == StatusCode::kFailedPrecondition);
  CHECK(std::memcmp(untouched.s, copy.s, sizeof copy.s) == 0);
}

TEST_CASE("return_stats: Welford in float agrees with the two-pass formulas") {
  ReturnStats s;
  CHECK(return_stats_std(s) == 0.0f);
  const float xs[] = {-3.5f, 180.25f, 179.0f, 12.0f, -0.5f, 199.75f};
  for (float x : xs) return_stats_add(s, x);
  double mean = 0;
  for (float x : xs) mean += x;
  mean /= 6;
  double var = 0;
  for (float x : xs) var += (x - mean) * (x - mean);
  CHECK(s.count == 6);
  CHECK(s.mean == doctest::Approx(mean).epsilon(1e-6));
  CHECK(return_stats_std(s) == doctest::Approx(std::sqrt(var / 6)).epsilon(1e-5));
  CHECK(s.min == -3.5f);
  CHECK(s.max == 199.75f);
}

TEST_CASE("a CartPole policy: its blob records the plant, sizes and box; its check is the box; plants are told apart") {
  PlantConfig cartpole;
  cartpole.kind = PlantKind::kCartPole;
  const ArchConfig arch = arch_for_sizes(ArchConfig{2, 8, Activation::kRelu}, 4, 2);
  std::vector<float> params(param_count(arch));
  Rng rng = rng_from_seed(4);
  mlp_init(MlpView{arch, params.data()}, rng);
  std::vector<std::uint8_t> blob(policy_blob_size(arch));
  std::size_t written = 0;
  // The pendulum cannot take a 4-input network, nor a 3-input one this plant.
  CHECK(policy_blob_save(MlpView{arch, params.data()}, blob.data(), blob.size(), &written).code ==
        StatusCode::kInvalidArgument);
  REQUIRE(policy_blob_save(MlpView{arch, params.data()}, blob.data(), blob.size(), &written, cartpole).ok());
  CHECK(written == 28u + 8u * 4u + 4u * params.size());
  CHECK(blob[17] == 1u);  // the plant
  CHECK(blob[18] == 4u);
  CHECK(blob[19] == 2u);
  PlantKind plant = PlantKind::kPendulum;
  REQUIRE(policy_blob_plant(blob.data(), blob.size(), &plant).ok());
  CHECK(plant == PlantKind::kCartPole);
  ArchConfig read;
  REQUIRE(policy_blob_arch(blob.data(), blob.size(), &read).ok());
  CHECK(read == arch);

  std::vector<float> storage(policy_storage_bytes(arch) / 4);
  Policy p;
  REQUIRE(policy_init_from_blob(&p, blob.data(), blob.size(), storage.data(), storage.size() * 4).ok());
  CHECK(p.plant == PlantKind::kCartPole);
  std::vector<std::uint8_t> again(blob.size());
  REQUIRE(policy_save(p, again.data(), again.size(), &written).ok());
  CHECK(again == blob);
  // Within the box (velocities unbounded), beyond it, and non-finite.
  std::uint32_t action = 9;
  float q[2];
  const float upright[4] = {0.0f, 1e30f, 0.1f, -1e30f};
  CHECK(policy_act_checked(p, upright, &action, q).ok());
  CHECK(action < 2u);
  const float far[4] = {4.9f, 0.0f, 0.0f, 0.0f};
  const Status outside = policy_act_checked(p, far, &action, q);
  CHECK(outside.code == StatusCode::kInvalidObservation);
  CHECK(std::strstr(outside.message, "box") != nullptr);
  CHECK(action == 0u);  // the safe action by the header's convention
  const float inf[4] = {0.0f, std::numeric_limits<float>::infinity(), 0.0f, 0.0f};
  CHECK(std::strstr(policy_act_checked(p, inf, &action, q).message, "NaN or an Inf") != nullptr);

  // Its greedy episodes are CartPole's; the pendulum's are refused (sizes).
  ReturnStats stats;
  Rng eval = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  REQUIRE(policy_evaluate(p, cartpole, eval, 3, &stats).ok());
  CHECK(stats.count == 3u);
  CHECK(stats.min >= 1.0f);
  CHECK(policy_evaluate(p, PlantConfig{}, eval, 3, &stats).code == StatusCode::kInvalidArgument);

  // A pendulum blob reports its plant: a CartPole caller refuses it by name.
  const ArchConfig pendulum_arch{2, 8, Activation::kRelu};
  std::vector<float> pendulum_params(param_count(pendulum_arch), 0.5f);
  std::vector<std::uint8_t> pendulum_blob(policy_blob_size(pendulum_arch));
  REQUIRE(policy_blob_save(MlpView{pendulum_arch, pendulum_params.data()}, pendulum_blob.data(),
                           pendulum_blob.size(), &written)
              .ok());
  REQUIRE(policy_blob_plant(pendulum_blob.data(), pendulum_blob.size(), &plant).ok());
  CHECK(plant == PlantKind::kPendulum);
  CHECK(std::string(plant_name(plant)) == "pendulum");
  // A blob whose sizes are not its plant's is corrupt.
  std::vector<std::uint8_t> lying = blob;
  lying[17] = 0;  // claims the pendulum with 4 inputs
  const std::uint32_t crc = crc32(lying.data(), lying.size() - 4);
  for (int k = 0; k < 4; ++k) lying[lying.size() - 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (8 * k));
  CHECK(policy_blob_plant(lying.data(), lying.size(), &plant).code == StatusCode::kCorruptData);
}
