// The hardware-in-the-loop example (platform/cortex-m/hil_loop.h): the
// firmware's own plant, a simulated rig, trained through the C API's act
// and tell. On the host it gives the hash tests/golden/hil_golden.txt
// holds, which fw_hil must print under qemu (tools/crosscheck); it fits
// the MCU budget; and the rig's readings and rewards are what its
// description declares.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "hil_loop.h"
#include "hil_rig.h"
#include "support/trainer_fixture.h"

namespace {
std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}
}  // namespace

TEST_CASE("hil: the example's run through act and tell gives the stored hash, within its storage budget") {
  auto storage = nasdqn_test::aligned_block(hil::kStorageBytes);
  std::vector<std::uint8_t> blob(6 * 1024);
  hil::RunResult run;
  const int s = hil::run_example(storage.get(), hil::kStorageBytes, blob.data(), blob.size(), &run);
  INFO(nasdqn_status_message(s));
  REQUIRE(s == NASDQN_OK);
  CHECK(run.storage_bytes <= hil::kStorageBytes);
  CHECK(run.switches >= 1u);  // the controller did change the network
  std::ifstream file(std::string(NASDQN_GOLDEN_DIR) + "/hil_golden.txt");
  std::string line, want;
  while (std::getline(file, line)) {
    if (line.rfind("golden ", 0) == 0) want = line;
  }
  REQUIRE_MESSAGE(!want.empty(), "missing tests/golden/hil_golden.txt (run tools/regen-golden --hil)");
  CHECK(want == "golden " + hex16(run.hash));
  // A second run in the same storage: the same bits.
  hil::RunResult again;
  REQUIRE(hil::run_example(storage.get(), hil::kStorageBytes, blob.data(), blob.size(), &again) == NASDQN_OK);
  CHECK(again.hash == run.hash);
}

TEST_CASE("hil: the trainer will not step the rig itself, and a storage block too small is refused") {
  nasdqn_trainer_config c;
  REQUIRE(hil::example_config(&c) == NASDQN_OK);
  std::size_t need = 0;
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  std::vector<unsigned char> storage(need);
  nasdqn_trainer* t = nullptr;
  REQUIRE(nasdqn_trainer_init(storage.data(), storage.size(), &c, &t) == NASDQN_OK);
  int ended = 7;
  CHECK(nasdqn_trainer_step(t, &ended) == NASDQN_FAILED_PRECONDITION);
  CHECK(ended == 0);
  hil::RunResult run;
  std::vector<std::uint8_t> blob(6 * 1024);
  CHECK(hil::run_example(storage.data(), need / 2u, blob.data(), blob.size(), &run) == NASDQN_BUFFER_TOO_SMALL);
  // A zeroed external description is refused by name.
  nasdqn_trainer_config zeroed = c;
  zeroed.external_observations = 0;
  const char* message = nullptr;
  CHECK(nasdqn_trainer_config_check(&zeroed, &message) == NASDQN_INVALID_ARGUMENT);
  CHECK(std::string(message).find("external.observations") != std::string::npos);
  // Another plant ignores the external members.
  zeroed.plant = NASDQN_PLANT_PENDULUM;
  CHECK(nasdqn_trainer_config_check(&zeroed, &message) == NASDQN_OK);
  // grow judges rungs by rollouts the rig cannot give.
  nasdqn_trainer_config grow;
  REQUIRE(nasdqn_trainer_config_mcu(&grow, NASDQN_AGENT_GROW) == NASDQN_OK);
  std::memcpy(&grow.plant, &c.plant, sizeof c - offsetof(nasdqn_trainer_config, plant));
  CHECK(nasdqn_trainer_config_check(&grow, &message) == NASDQN_INVALID_ARGUMENT);
}

TEST_CASE("hil: the rig's readings stay in its declared box and its rewards in the declared range") {
  nasdqn_trainer_config c;
  REQUIRE(hil::example_config(&c) == NASDQN_OK);
  hil::Rig rig;
  hil::rig_seed(&rig, 99u);
  float reading[hil::kObservations];
  int terminated = 0, truncated = 0;
  for (int episode = 0; episode < 200; ++episode) {
    hil::rig_reset(&rig, reading);
    CHECK(reading[0] >= -1.0f);
    CHECK(reading[0] < 1.0f);
    for (std::uint32_t t = 0;; ++t) {
      // One voltage per episode: at +-1 the load reaches a limit switch.
      const hil::RigStep step = hil::rig_apply(&rig, static_cast<std::uint32_t>(episode % 3), reading);
      for (std::uint32_t d = 0; d < hil::kObservations; ++d) {
        CHECK(reading[d] >= c.external_low[d]);
        CHECK(reading[d] <= c.external_high[d]);
      }
      CHECK(step.reward >= c.external_reward_min);
      CHECK(step.reward <= c.external_reward_max);
      terminated += step.terminated;
      truncated += step.truncated;
      if (step.terminated || step.truncated) {
        CHECK(t + 1u <= c.external_horizon);
        break;
      }
    }
  }
  CHECK(terminated > 0);  // both ends happen
  CHECK(truncated > 0);
}
