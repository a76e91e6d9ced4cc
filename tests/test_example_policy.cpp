// The policy the Cortex-M4F controller firmware carries in flash
// (platform/cortex-m/example_policy.h, a `nasdqn export --format header`
// output): on the host, its 10-episode greedy evaluation from the states of
// `nasdqn evaluate --episodes 10 --seed 1` has the mean-return bits stored in
// tests/golden/m4_controller.txt, the value the firmware must print
// (m4_controller_firmware in platform/cortex-m). Also: the header's weights
// are the blob it names (CRC), and the firmware's control loop equals
// policy_evaluate.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/hex_text.h"
#include "../platform/cortex-m/example_policy.h"
#include "nasdqn/checkpoint.h"
#include "nasdqn/policy.h"

using namespace nasdqn;

namespace {

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The last `golden <hex>` line of tests/golden/m4_controller.txt.
std::string stored_golden() {
  std::ifstream in(std::string(NASDQN_GOLDEN_DIR) + "/m4_controller.txt");
  std::string line;
  std::string hex;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    std::string value;
    if (words >> key >> value && key == "golden") hex = value;
  }
  return hex;
}

using nasdqn_test::hex8;

}  // namespace

TEST_CASE("example policy header: the weights are the blob it was generated from") {
  static float scratch[example_policy::kScratchFloats];
  Policy policy;
  REQUIRE(example_policy::make_policy(&policy, scratch).ok());
  std::vector<std::uint8_t> blob(policy_blob_size(example_policy::kArch));
  std::size_t written = 0;
  REQUIRE(policy_blob_save(policy.net, blob.data(), blob.size(), &written).ok());
  REQUIRE(written == blob.size());
  // kBlobCrc32 is the CRC-32 of the whole blob file, its own CRC field included.
  CHECK(crc32(blob.data(), blob.size()) == example_policy::kBlobCrc32);
  // A few KB of flash.
  CHECK(sizeof example_policy::kParams <= 8u * 1024u);
}

TEST_CASE("example policy: 10 greedy episodes, seed 1, give the stored mean-return bits") {
  static float scratch[example_policy::kScratchFloats];
  Policy policy;
  REQUIRE(example_policy::make_policy(&policy, scratch).ok());
  const PendulumConfig plant;
  Rng rng = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  ReturnStats stats;
  REQUIRE(policy_evaluate(policy, pendulum_plant(plant), rng, 10, &stats).ok());
  REQUIRE(stats.count == 10u);

  // The firmware's loop (fw_controller.cpp, apps/controller_example.cpp).
  Rng states = rng_for_stream(kEvaluationSeed, RngStream::kEvaluation);
  ReturnStats loop;
  for (int episode = 0; episode < 10; ++episode) {
    PendulumState state = pendulum_reset(plant, states);
    float observation[kObservationSize];
    pendulum_observe(state, observation);
    float episode_return = 0.0f;
    for (std::uint32_t t = 0; t < plant.horizon; ++t) {
      const std::uint32_t action = policy_act(policy, observation);
      const PendulumStep step = pendulum_step_unchecked(plant, &state, action);
      episode_return = episode_return + step.reward;
      for (int d = 0; d < kObservationSize; ++d) observation[d] = step.observation[d];
    }
    return_stats_add(loop, episode_return);
  }
  CHECK(bits(loop.mean) == bits(stats.mean));

  const std::string want = stored_golden();
  REQUIRE_FALSE(want.empty());
  MESSAGE("example policy mean_return " << stats.mean << " golden: " << hex8(bits(stats.mean)));
  CHECK(hex8(bits(stats.mean)) == want);
}
