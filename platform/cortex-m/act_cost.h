// The workload of the act-cost measurement (platform/cortex-m/README.md,
// "Cost of one action"),
// shared by the firmware that counts its instructions
// (platform/cortex-m/fw_act_cost.cpp), the host test that checks the
// firmware computed the host's Q-values (tests/test_act_cost.cpp) and
// golden_print --act-cost (tests/golden/m4_act_cost.txt). One definition,
// so the three cannot drift apart.
//
// The shapes, the weights and the observations are those of
// `nasdqn bench --act` (apps/src/bench/bench_act.cpp): the 9 ReLU shapes
// L in {2,3,4} x U in {32,64,128}, weights from mlp_init with
// rng_from_seed(1), then from the same generator a ring of 64 observations
// near upright (theta ~ U(-0.5, 0.5), omega ~ U(-1, 1)). Only the shape
// sets the cost (policy_act does the same work on every call); the values
// make the Q-value hash a check of the arithmetic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "nasdqn/arch.h"
#include "nasdqn/checkpoint.h"
#include "nasdqn/mlp.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/policy.h"
#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace act_cost {

constexpr int kShapeCount = 9;
// In the order of `nasdqn bench --act` and of the table in
// platform/cortex-m/README.md.
constexpr nasdqn::ArchConfig kShapes[kShapeCount] = {
    {2, 32, nasdqn::Activation::kRelu},  {2, 64, nasdqn::Activation::kRelu},  {2, 128, nasdqn::Activation::kRelu},
    {3, 32, nasdqn::Activation::kRelu},  {3, 64, nasdqn::Activation::kRelu},  {3, 128, nasdqn::Activation::kRelu},
    {4, 32, nasdqn::Activation::kRelu},  {4, 64, nasdqn::Activation::kRelu},  {4, 128, nasdqn::Activation::kRelu},
};
constexpr std::uint64_t kSeed = 1;
// A power of two, so a timing loop can step through the ring with a mask.
constexpr std::uint32_t kRing = 64;
// The largest shape, 4x128: 50,435 parameters (197 KiB), 2 x 128 floats of scratch.
constexpr std::size_t kMaxParams = nasdqn::param_count(kShapes[kShapeCount - 1]);
constexpr std::size_t kMaxScratchFloats = nasdqn::policy_scratch_bytes(kShapes[kShapeCount - 1]) / sizeof(float);

// Writes the weights of `arch` into params (param_count(arch) floats) and
// the kRing observations into observations (3 * kRing floats), then builds
// the policy over them (params must outlive it).
inline nasdqn::Status setup(const nasdqn::ArchConfig& arch, float* params, float* scratch, std::size_t scratch_bytes,
                            float* observations, nasdqn::Policy* policy) {
  nasdqn::Rng rng = nasdqn::rng_from_seed(kSeed);
  nasdqn::mlp_init(nasdqn::MlpView{arch, params}, rng);
  for (std::uint32_t k = 0; k < kRing; ++k) {
    nasdqn::PendulumState s;
    s.theta = nasdqn::rng_uniform(rng, -0.5f, 0.5f);
    s.omega = nasdqn::rng_uniform(rng, -1.0f, 1.0f);
    nasdqn::pendulum_observe(s, observations + 3u * k);
  }
  return nasdqn::policy_init(policy, arch, params, nasdqn::param_count(arch), scratch, scratch_bytes);
}

// CRC-32 (nasdqn::crc32) of the Q-values of the kRing observations in ring
// order, each float as its IEEE bits, least significant byte first. Also
// checks that policy_act picks the greedy action of those Q-values and that
// policy_act_checked accepts every observation with the same action and the
// same Q-value bits: false in *act_agrees if one of them does not for some
// observation.
inline std::uint32_t q_hash(nasdqn::Policy& policy, const float* observations, bool* act_agrees) {
  std::uint8_t bytes[kRing * nasdqn::kActionCount * 4u];
  std::size_t n = 0;
  bool agrees = true;
  for (std::uint32_t k = 0; k < kRing; ++k) {
    float q[nasdqn::kActionCount];
    const std::uint32_t greedy = nasdqn::policy_q_values(policy, observations + 3u * k, q);
    if (nasdqn::policy_act(policy, observations + 3u * k) != greedy) agrees = false;
    float q_checked[nasdqn::kActionCount];
    std::uint32_t checked = nasdqn::kActionCount;
    if (!nasdqn::policy_act_checked(policy, observations + 3u * k, &checked, q_checked).ok() || checked != greedy ||
        std::memcmp(q_checked, q, sizeof q) != 0) {
      agrees = false;
    }
    for (int a = 0; a < nasdqn::kActionCount; ++a) {
      std::uint32_t b = 0;
      std::memcpy(&b, &q[a], sizeof b);
      for (int byte = 0; byte < 4; ++byte) bytes[n++] = static_cast<std::uint8_t>(b >> (8 * byte));
    }
  }
  *act_agrees = agrees;
  return nasdqn::crc32(bytes, n);
}

// The golden line's hash: CRC-32 of the 9 shapes' q_hash values in shape
// order, each least significant byte first.
inline std::uint32_t combined_hash(const std::uint32_t* q_hashes) {
  std::uint8_t bytes[kShapeCount * 4];
  for (int s = 0; s < kShapeCount; ++s) {
    for (int byte = 0; byte < 4; ++byte) bytes[4 * s + byte] = static_cast<std::uint8_t>(q_hashes[s] >> (8 * byte));
  }
  return nasdqn::crc32(bytes, sizeof bytes);
}

}  // namespace act_cost
