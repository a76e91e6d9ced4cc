// The act-cost workload (platform/cortex-m/act_cost.h) on the host: its
// Q-value hashes are the ones stored in tests/golden/m4_act_cost.txt, which
// the Cortex-M4F image fw_act_cost must print (m4_act_cost_firmware in
// platform/cortex-m). Also: the workload is the one `nasdqn bench --act`
// times, and the hash changes when a Q-value does.
#include <doctest/doctest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/hex_text.h"
#include "../platform/cortex-m/act_cost.h"

using namespace nasdqn;

namespace {

struct Stored {
  std::map<std::string, std::pair<std::size_t, std::string>> shapes;  // shape -> (weights, q hash)
  std::string golden;
};

Stored stored() {
  Stored s;
  std::ifstream in(std::string(NASDQN_GOLDEN_DIR) + "/m4_act_cost.txt");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "act") {
      std::string shape, w, q, hash;
      std::size_t weights = 0;
      if (words >> shape >> w >> weights >> q >> hash && w == "weights" && q == "q") {
        s.shapes[shape] = {weights, hash};
      }
    } else if (key == "golden") {
      words >> s.golden;
    }
  }
  return s;
}

using nasdqn_test::hex8;

std::string shape_name(const ArchConfig& arch) {
  return std::to_string(arch.layers) + "x" + std::to_string(arch.units);
}

}  // namespace

TEST_CASE("act-cost workload: the Q-value hashes of the 9 shapes are the stored ones") {
  const Stored want = stored();
  REQUIRE(want.shapes.size() == static_cast<std::size_t>(act_cost::kShapeCount));
  std::vector<float> params(act_cost::kMaxParams);
  std::vector<float> scratch(act_cost::kMaxScratchFloats);
  std::vector<float> observations(3u * act_cost::kRing);
  std::uint32_t hashes[act_cost::kShapeCount];
  for (int s = 0; s < act_cost::kShapeCount; ++s) {
    const ArchConfig& arch = act_cost::kShapes[s];
    CAPTURE(shape_name(arch));
    Policy policy;
    REQUIRE(act_cost::setup(arch, params.data(), scratch.data(), scratch.size() * sizeof(float), observations.data(),
                            &policy)
                .ok());
    bool agrees = false;
    hashes[s] = act_cost::q_hash(policy, observations.data(), &agrees);
    CHECK(agrees);
    const auto it = want.shapes.find(shape_name(arch));
    REQUIRE(it != want.shapes.end());
    CHECK(it->second.first == param_count(arch));
    CHECK(hex8(hashes[s]) == it->second.second);
  }
  CHECK(hex8(act_cost::combined_hash(hashes)) == want.golden);
}

TEST_CASE("act-cost workload: the shapes and weights of nasdqn bench --act, largest 4x128") {
  CHECK(act_cost::kShapes[0] == ArchConfig{2, 32, Activation::kRelu});
  CHECK(act_cost::kShapes[act_cost::kShapeCount - 1] == ArchConfig{4, 128, Activation::kRelu});
  CHECK(act_cost::kMaxParams == 50435u);
  // The weights are mlp_init's from rng_from_seed(1), as in bench_act.cpp.
  const ArchConfig arch = act_cost::kShapes[0];
  std::vector<float> params(param_count(arch)), direct(param_count(arch));
  std::vector<float> scratch(act_cost::kMaxScratchFloats), observations(3u * act_cost::kRing);
  Policy policy;
  REQUIRE(act_cost::setup(arch, params.data(), scratch.data(), scratch.size() * sizeof(float), observations.data(),
                          &policy)
              .ok());
  Rng rng = rng_from_seed(1);
  mlp_init(MlpView{arch, direct.data()}, rng);
  CHECK(params == direct);
}

TEST_CASE("act-cost workload: the hash changes with one Q-value") {
  const ArchConfig arch = act_cost::kShapes[0];
  std::vector<float> params(param_count(arch));
  std::vector<float> scratch(act_cost::kMaxScratchFloats), observations(3u * act_cost::kRing);
  Policy policy;
  REQUIRE(act_cost::setup(arch, params.data(), scratch.data(), scratch.size() * sizeof(float), observations.data(),
                          &policy)
              .ok());
  bool agrees = false;
  const std::uint32_t before = act_cost::q_hash(policy, observations.data(), &agrees);
  // The last output bias (0 after mlp_init) moves the Q-values of action 2 only.
  params.back() = 1.0f;
  CHECK(act_cost::q_hash(policy, observations.data(), &agrees) != before);
}
