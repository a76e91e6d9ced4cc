// The observation check of policy_act_checked: a valid observation gets the
// unchecked path's Q-values and action bit for bit (several architectures,
// readings from the plant, every bound exactly), each class of invalid
// reading is refused with kInvalidObservation, the safe action and NaN
// Q-values, and the limits are validated wherever they are given.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "nasdqn/mlp.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/policy.h"
#include "nasdqn/rng.h"

using namespace nasdqn;

namespace {

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

float from_bits(std::uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

constexpr std::uint32_t kQuietNanBits = 0x7FC00000u;
const float kInf = std::numeric_limits<float>::infinity();

// A network with mlp_init's weights and every bias drawn too, so that the
// three Q-values differ and the greedy action depends on the observation.
struct Net {
  ArchConfig arch;
  std::vector<float> params;
  std::vector<float> scratch;
  Policy policy;

  explicit Net(const ArchConfig& a, std::uint64_t seed, const ObservationLimits& limits = ObservationLimits{})
      : arch(a), params(param_count(a)), scratch(policy_scratch_bytes(a) / sizeof(float)) {
    Rng rng = rng_from_seed(seed);
    mlp_init(MlpView{arch, params.data()}, rng);
    for (float& p : params) {
      if (p == 0.0f) p = rng_uniform(rng, -0.5f, 0.5f);
    }
    REQUIRE(policy_init(&policy, arch, params.data(), params.size(), scratch.data(), scratch.size() * sizeof(float),
                        limits)
                .ok());
  }
};

// Readings the plant produces (theta over the whole circle, omega over the
// whole saturation range), then every bound of the default limits exactly,
// pairs whose norm is far from 1, signed zeros and subnormals.
std::vector<float> valid_observations(const ObservationLimits& limits) {
  std::vector<float> obs;
  Rng rng = rng_from_seed(42);
  for (int k = 0; k < 200; ++k) {
    PendulumState s;
    s.theta = rng_uniform(rng, -3.1415926f, 3.1415926f);
    s.omega = rng_uniform(rng, -limits.max_speed, limits.max_speed);
    float o[3];
    pendulum_observe(s, o);
    obs.insert(obs.end(), o, o + 3);
  }
  const float unit = 1.0f + limits.tolerance;
  const float speed = limits.max_speed + limits.tolerance;
  const float m = limits.max_speed;
  const float edges[] = {
      unit, 0.0f, speed,  -unit, 0.0f, -speed, 0.0f, unit, m,     0.0f, -unit, -m,
      1.0f, 0.0f, 0.0f,   -1.0f, 0.0f, 0.0f,   unit, unit, speed, -unit, -unit, -speed,
      0.0f, 0.0f, 0.0f,   -0.0f, -0.0f, -0.0f, 1e-40f, -1e-40f, 1e-40f,
      std::nextafter(unit, 0.0f), std::nextafter(-unit, 0.0f), std::nextafter(speed, 0.0f),
  };
  obs.insert(obs.end(), edges, edges + sizeof edges / sizeof edges[0]);
  return obs;
}

void check_refused(Policy& policy, const float* obs, const char* reason_word) {
  std::uint32_t action = 77;
  float q[3] = {1.0f, 2.0f, 3.0f};
  const Status s = policy_act_checked(policy, obs, &action, q);
  CHECK(s.code == StatusCode::kInvalidObservation);
  CHECK(action == kSafeAction);
  for (float v : q) CHECK(bits(v) == kQuietNanBits);
  CHECK(std::string(s.message).find(reason_word) != std::string::npos);
  // Without q_out: the same status and action.
  action = 77;
  CHECK(policy_act_checked(policy, obs, &action, nullptr).code == StatusCode::kInvalidObservation);
  CHECK(action == kSafeAction);
}

}  // namespace

TEST_CASE("the safe action is zero torque and the default limits are the paper pendulum's") {
  const PendulumConfig env;
  CHECK(static_cast<float>(kSafeAction) - 1.0f == 0.0f);  // tau = (a - 1) tau_max
  PendulumState s;
  PendulumState t = s;
  // Zero torque from rest upright stays at rest: no energy added.
  const PendulumStep step = pendulum_step_unchecked(env, &t, kSafeAction);
  CHECK(t.omega == 0.0f);
  CHECK(step.reward == 1.0f);
  const Policy fresh;
  CHECK(fresh.limits.max_speed == env.max_speed);
  CHECK(fresh.limits.max_speed == 8.0f);
  CHECK(fresh.limits.tolerance == kObservationTolerance);
  CHECK(observation_limits_for(env).max_speed == env.max_speed);
  PendulumConfig fast;
  fast.max_speed = 12.0f;
  CHECK(observation_limits_for(fast).max_speed == 12.0f);
  CHECK(observation_limits_validate(ObservationLimits{}).ok());
}

TEST_CASE("a valid observation: the checked path gives the unchecked Q-values and action bit for bit") {
  const ArchConfig archs[] = {
      {1, 2, Activation::kRelu},       {2, 32, Activation::kRelu},  {3, 64, Activation::kTanh},
      {2, 16, Activation::kLeakyRelu}, {4, 128, Activation::kRelu}, {1, 8, Activation::kTanh},
  };
  const ObservationLimits custom{3.0f, 0.25f};
  for (const ObservationLimits& limits : {ObservationLimits{}, custom}) {
    const std::vector<float> obs = valid_observations(limits);
    std::uint64_t seed = 3;
    int actions_seen[3] = {0, 0, 0};
    for (const ArchConfig& arch : archs) {
      char name[24];
      arch_name(arch, name, sizeof name);
      CAPTURE(name);
      CAPTURE(limits.max_speed);
      Net net(arch, seed++, limits);
      for (std::size_t i = 0; i < obs.size(); i += 3) {
        CAPTURE(i / 3);
        float q_unchecked[3], q_checked[3];
        const std::uint32_t a_unchecked = policy_q_values(net.policy, &obs[i], q_unchecked);
        std::uint32_t a_checked = 99;
        REQUIRE(observation_check(net.policy.limits, &obs[i]).ok());
        REQUIRE(policy_act_checked(net.policy, &obs[i], &a_checked, q_checked).ok());
        CHECK(a_checked == a_unchecked);
        for (int j = 0; j < 3; ++j) CHECK(bits(q_checked[j]) == bits(q_unchecked[j]));
        std::uint32_t a_no_q = 99;
        REQUIRE(policy_act_checked(net.policy, &obs[i], &a_no_q, nullptr).ok());
        CHECK(a_no_q == policy_act(net.policy, &obs[i]));
        ++actions_seen[a_checked];
      }
    }
    // The comparison covers every greedy action.
    CHECK(actions_seen[0] > 0);
    CHECK(actions_seen[1] > 0);
    CHECK(actions_seen[2] > 0);
  }
}

TEST_CASE("each class of invalid observation is refused with the safe action and NaN Q-values") {
  Net net({2, 32, Activation::kRelu}, 7);
  const ObservationLimits& lim = net.policy.limits;
  const float unit = 1.0f + lim.tolerance;
  const float speed = lim.max_speed + lim.tolerance;
  const float nans[] = {std::numeric_limits<float>::quiet_NaN(), from_bits(0xFFC00000u), from_bits(0x7F800001u),
                        from_bits(0x7FFFFFFFu)};
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    for (float bad : {nans[0], nans[1], nans[2], nans[3], kInf, -kInf}) {
      CAPTURE(bits(bad));
      float obs[3] = {1.0f, 0.0f, 0.0f};
      obs[k] = bad;
      check_refused(net.policy, obs, "NaN or an Inf");
    }
  }
  // |omega| just beyond max_speed + tolerance, and far beyond.
  for (float w : {std::nextafter(speed, kInf), -std::nextafter(speed, kInf), 8.01f, -8.01f, 100.0f, FLT_MAX,
                  -FLT_MAX}) {
    CAPTURE(w);
    const float obs[3] = {1.0f, 0.0f, w};
    check_refused(net.policy, obs, "omega");
  }
  // cos or sin outside [-1 - tol, 1 + tol].
  for (int k = 0; k < 2; ++k) {
    for (float c : {std::nextafter(unit, kInf), -std::nextafter(unit, kInf), 1.01f, -1.01f, 57.3f, FLT_MAX}) {
      CAPTURE(k);
      CAPTURE(c);
      float obs[3] = {0.0f, 0.0f, 0.0f};
      obs[k] = c;
      check_refused(net.policy, obs, "cos or sin");
    }
  }
  // Several faults at once: named by the first class, still refused.
  const float all_bad[3] = {nans[0], 5.0f, 50.0f};
  check_refused(net.policy, all_bad, "NaN");
  const float both[3] = {2.0f, 0.0f, 9.0f};
  check_refused(net.policy, both, "omega");
}

TEST_CASE("policy_act_checked: null arguments and an uninitialised policy are refused safely") {
  Net net({1, 2, Activation::kRelu}, 1);
  const float obs[3] = {1.0f, 0.0f, 0.0f};
  std::uint32_t action = 77;
  float q[3] = {1.0f, 2.0f, 3.0f};
  CHECK(policy_act_checked(net.policy, nullptr, &action, q).code == StatusCode::kInvalidArgument);
  CHECK(action == kSafeAction);
  for (float v : q) CHECK(bits(v) == kQuietNanBits);
  q[0] = 1.0f;
  CHECK(policy_act_checked(net.policy, obs, nullptr, q).code == StatusCode::kInvalidArgument);
  CHECK(bits(q[0]) == kQuietNanBits);
  Policy empty;
  action = 77;
  CHECK(policy_act_checked(empty, obs, &action, nullptr).code == StatusCode::kFailedPrecondition);
  CHECK(action == kSafeAction);
}

TEST_CASE("observation limits: validated at init and by the setter, which keeps the old ones on failure") {
  const ObservationLimits bad[] = {
      {0.0f, 1e-3f},  {-8.0f, 1e-3f},  {8.0f, 0.0f},     {8.0f, -1e-3f},   {-0.0f, 1e-3f},
      {NAN, 1e-3f},   {8.0f, NAN},     {kInf, 1e-3f},    {8.0f, kInf},     {FLT_MAX, FLT_MAX},
  };
  const StatusCode want[] = {
      StatusCode::kInvalidArgument, StatusCode::kInvalidArgument, StatusCode::kInvalidArgument,
      StatusCode::kInvalidArgument, StatusCode::kInvalidArgument, StatusCode::kNonFinite,
      StatusCode::kNonFinite,       StatusCode::kNonFinite,       StatusCode::kNonFinite,
      StatusCode::kNonFinite,
  };
  Net net({1, 2, Activation::kRelu}, 1);
  const ArchConfig arch = net.arch;
  for (std::size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    CAPTURE(k);
    CHECK(observation_limits_validate(bad[k]).code == want[k]);
    CHECK(policy_set_observation_limits(net.policy, bad[k]).code == want[k]);
    CHECK(net.policy.limits.max_speed == 8.0f);
    CHECK(net.policy.limits.tolerance == kObservationTolerance);
    // policy_init refuses them too and leaves the Policy as it was.
    Policy p;
    p.scratch_a = net.scratch.data();
    CHECK(policy_init(&p, arch, net.params.data(), net.params.size(), net.scratch.data(),
                      net.scratch.size() * sizeof(float), bad[k])
              .code == want[k]);
    CHECK(p.net.params == nullptr);
    CHECK(p.scratch_a == net.scratch.data());
  }
  // New limits move the bounds: 2.5 rad/s passes at max_speed 2, tolerance
  // 0.5, the next float above it does not; and the Q-values are unchanged.
  REQUIRE(policy_set_observation_limits(net.policy, ObservationLimits{2.0f, 0.5f}).ok());
  const float edge[3] = {1.5f, -1.5f, 2.5f};
  std::uint32_t action = 0;
  float q[3], q_ref[3];
  CHECK(policy_act_checked(net.policy, edge, &action, q).ok());
  CHECK(action == policy_q_values(net.policy, edge, q_ref));
  for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(q_ref[j]));
  const float beyond[3] = {1.5f, -1.5f, std::nextafter(2.5f, kInf)};
  check_refused(net.policy, beyond, "omega");
  // And the same limits given at init from a blob.
  std::vector<std::uint8_t> blob(policy_blob_size(arch));
  std::size_t written = 0;
  REQUIRE(policy_blob_save(net.policy.net, blob.data(), blob.size(), &written).ok());
  std::vector<float> storage(policy_storage_bytes(arch) / sizeof(float));
  Policy from_blob;
  REQUIRE(policy_init_from_blob(&from_blob, blob.data(), blob.size(), storage.data(), storage.size() * sizeof(float),
                                ObservationLimits{2.0f, 0.5f})
              .ok());
  CHECK(policy_act_checked(from_blob, edge, &action, q).ok());
  check_refused(from_blob, beyond, "omega");
  Policy refused;
  CHECK(policy_init_from_blob(&refused, blob.data(), blob.size(), storage.data(), storage.size() * sizeof(float),
                              ObservationLimits{2.0f, 0.0f})
            .code == StatusCode::kInvalidArgument);
  CHECK(refused.net.params == nullptr);
}

TEST_CASE("the invalid-observation status has its own code and a readable name") {
  CHECK(static_cast<int>(StatusCode::kInvalidObservation) == 8);
  CHECK(std::string(status_code_name(StatusCode::kInvalidObservation)) == "invalid_observation");
  CHECK(std::string(status_code_name(StatusCode::kFailedPrecondition)) != "invalid_observation");
}
