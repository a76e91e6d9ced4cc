// The microcontroller profile (lib/include/nasdqn/mcu_profile.h): it fits
// the documented RAM budget, and its golden run reproduces
// tests/golden/mcu_golden.txt, the hash the Cortex-M4F firmware must print.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "nasdqn/mcu_profile.h"
#include "support/golden_text.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;

namespace {
std::vector<std::string> lines_of_file(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

// The agent lines and the golden line: the header comments may be reworded.
std::vector<std::string> data_lines(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& l : lines) {
    if (!l.empty() && l[0] != '#') out.push_back(l);
  }
  return out;
}
}  // namespace

TEST_CASE("the MCU search space is L {1,2} x U {8,16,32} x 3 activations and holds the fixed baselines") {
  constexpr SearchSpace space = mcu_search_space();
  static_assert(space.size == 18, "18 configurations");
  CHECK(search_space_validate(space).ok());
  CHECK(max_param_count(space) == 1283u);
  CHECK(search_space_find(space, mcu_fixed_small()) == 0);
  CHECK(search_space_find(space, mcu_fixed_medium()) >= 0);
  CHECK(search_space_find(space, mcu_fixed_large()) == 15);
  CHECK(param_count(mcu_fixed_small()) == 59u);
  CHECK(param_count(mcu_fixed_medium()) == 387u);
  CHECK(param_count(mcu_fixed_large()) == 1283u);
}

TEST_CASE("every agent of the profile and of its golden run validates and needs at most kMcuStorageBytes") {
  for (std::uint32_t a = 0; a < kMcuGoldenAgentCount; ++a) {
    CAPTURE(a);
    for (const TrainerConfig& c : {mcu_profile_config(a), mcu_golden_config(a)}) {
      const Status s = trainer_config_validate(c);
      REQUIRE_MESSAGE(s.ok(), std::string(s.message));
      std::size_t bytes = 0;
      REQUIRE(trainer_storage_bytes(c, &bytes).ok());
      CHECK(bytes <= kMcuStorageBytes);
      CHECK(c.dqn.learning_starts <= replay_kept_count(c.dqn.replay_capacity, c.prune_keep_fraction));
    }
  }
  CHECK(mcu_storage_bytes() == kMcuStorageBytes);
  CHECK(mcu_golden_storage_bytes() == kMcuStorageBytes);
}

TEST_CASE("the profile's footprint is the documented one (a test that fails when it grows)") {
  TrainerFootprint fp;
  REQUIRE(trainer_footprint(mcu_profile_config(0), &fp).ok());
  CHECK(fp.networks == 20736u);
  CHECK(fp.gradients == 9280u);  // 1,283-float gradient + 1,024-float transpose (32x32)
  CHECK(fp.activations == 18944u);
  CHECK(fp.replay == 48000u);
  CHECK(fp.probes == 4672u);
  CHECK(fp.total == kMcuStorageBytes);
  CHECK(fp.max_params == 1283u);
}

TEST_CASE("storage + Trainer + stack reserve fit the 128 KiB RAM budget") {
  // sizeof(Trainer) on this host bounds the 32-bit target's (pointers are
  // 8 bytes here, 4 there; everything else has the same layout rules).
  const std::size_t need = kMcuStorageBytes + sizeof(Trainer) + kMcuStackReserveBytes;
  MESSAGE("MCU profile: storage " << kMcuStorageBytes << " B + Trainer " << sizeof(Trainer)
                                  << " B + stack reserve " << kMcuStackReserveBytes << " B = " << need
                                  << " B of " << kMcuRamBudgetBytes << " B");
  CHECK(need <= kMcuRamBudgetBytes);
  // What is left is the firmware's own data and bss (platform/cortex-m
  // needs well under 1 KiB of it).
  CHECK(kMcuRamBudgetBytes - need >= 4096u);
}

TEST_CASE("the full-length profile trains: two 200-step episodes with updates") {
  nasdqn_test::TrainerBox box(mcu_profile_config(0));
  trainer_run_episode(*box, nullptr);
  trainer_run_episode(*box, nullptr);
  CHECK(box->episodes_done == 2u);
  CHECK(box->total_steps == 400u);
  CHECK(box->total_updates == 400u - kMcuLearningStarts + 1u);
}

TEST_CASE("the MCU golden run reproduces tests/golden/mcu_golden.txt bit for bit") {
  static nasdqn_test::GoldenRun run;
  run.count = kMcuGoldenAgentCount;
  auto block = nasdqn_test::aligned_block(kMcuStorageBytes);
  const Status s = mcu_golden_hash(block.get(), kMcuStorageBytes, run.agents, &run.combined);
  REQUIRE_MESSAGE(s.ok(), std::string(s.message));
  // The run exercises switches (transfer, Q drift, pruning) for both NAS
  // agents, none for the fixed ones.
  CHECK(run.agents[0].switches >= 1u);
  CHECK(run.agents[1].switches >= 1u);
  for (int a = 2; a < 5; ++a) CHECK(run.agents[a].switches == 0u);

  const std::vector<std::string> want =
      data_lines(lines_of_file(std::string(NASDQN_GOLDEN_DIR) + "/mcu_golden.txt"));
  REQUIRE_MESSAGE(!want.empty(), "missing tests/golden/mcu_golden.txt (run tools/regen-golden)");
  const std::vector<std::string> got = data_lines(lines_of(nasdqn_test::golden_text(run)));
  REQUIRE(want.size() == got.size());
  for (std::size_t k = 0; k < want.size(); ++k) CHECK(got[k] == want[k]);
  MESSAGE("mcu golden: " << nasdqn_test::hex64(run.combined));
}

TEST_CASE("the profile's grow agent climbs 1x8 -> 2x32 and fits the 128 KiB budget beside the Trainer") {
  const TrainerConfig c = mcu_profile_config(kMcuGrowAgentIndex);
  REQUIRE(c.agent == AgentKind::kGrow);
  REQUIRE(c.grow.ladder.size == 4u);
  CHECK(c.grow.ladder.rungs[0] == ArchConfig{1, 8, Activation::kRelu});
  CHECK(c.grow.ladder.rungs[3] == mcu_fixed_large());
  CHECK(c.grow.interval_episodes == GrowConfig{}.interval_episodes);  // not the golden scenario's
  TrainerFootprint fp;
  REQUIRE(trainer_footprint(c, &fp).ok());
  CHECK(fp.total == kMcuGrowStorageBytes);
  CHECK(fp.max_params == 1283u);
  const std::size_t need = kMcuGrowStorageBytes + sizeof(Trainer) + kMcuStackReserveBytes;
  MESSAGE("MCU profile, grow: storage " << kMcuGrowStorageBytes << " B + Trainer " << sizeof(Trainer)
                                        << " B + stack reserve " << kMcuStackReserveBytes << " B = " << need
                                        << " B of " << kMcuRamBudgetBytes << " B");
  CHECK(need <= kMcuRamBudgetBytes);
  CHECK(kMcuRamBudgetBytes - need >= 4096u);
  nasdqn_test::TrainerBox box(c);
  trainer_run_episode(*box, nullptr);
  CHECK(box->episodes_done == 1u);
}
