// Every way out of the library deploys the same network: a C caller who
// trains on the device and exports with nasdqn_trainer_policy_blob gets the
// bytes `nasdqn train` writes as the run's policy file, also when
// Algorithm 1's update after the final episode switched (the online network
// is then a freshly transferred one that never trained), and for grow with
// a deployment rule (a kept network, not the online one).
#include <doctest/doctest.h>

#include <cstring>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "nasdqn/nasdqn.h"
#include "common/run_files.h"

using namespace nasdqn_app_test;

namespace {

// The C configuration both sides use: the MCU profile's space and memory
// knobs, 6 episodes of 30 steps, M = 2 (grow: a check every 2 episodes).
nasdqn_trainer_config c_config(std::uint32_t agent, std::uint64_t seed) {
  nasdqn_trainer_config c;
  REQUIRE(nasdqn_trainer_config_mcu(&c, agent) == NASDQN_OK);
  c.seed = seed;
  c.total_episodes = 6;
  c.interval_episodes = 2;
  c.horizon = 30;
  c.learning_starts = 40;
  c.grow_interval_episodes = 2;
  c.grow_patience = 0;
  c.grow_plateau_tolerance = 0.0f;
  c.grow_stop_when_unhelped = 0;
  c.grow_eval_episodes = 4;
  return c;
}

// The same run through `nasdqn train`.
std::string train_args(const char* agent, std::uint64_t seed, const std::string& out, const std::string& extra) {
  return std::string("train --agent ") + agent + " --seed " + std::to_string(seed) +
         " --episodes 6 --interval 2 --set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=32 "
         "--set dqn.replay_capacity=1500 --set probe_states=16 --set space.layers=1,2 --set space.units=8,16,32 "
         "--set grow.ladder=1x8-relu,1x16-relu,2x16-relu,2x32-relu --set grow.interval=2 --set grow.patience=0 "
         "--set grow.plateau_tolerance=0 --set grow.stop_when_unhelped=false --set grow.eval_episodes=4 " +
         extra + " --out '" + out + "'";
}

std::string c_blob(const nasdqn_trainer_config& c) {
  size_t need = 0;
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  std::vector<unsigned char> storage(need);
  nasdqn_trainer* t = nullptr;
  REQUIRE(nasdqn_trainer_init(storage.data(), storage.size(), &c, &t) == NASDQN_OK);
  while (nasdqn_trainer_step(t, nullptr) == NASDQN_OK) {
  }
  size_t written = 0;
  REQUIRE(nasdqn_trainer_policy_blob(t, nullptr, 0, &need) == NASDQN_BUFFER_TOO_SMALL);
  std::string blob(need, '\0');
  REQUIRE(nasdqn_trainer_policy_blob(t, reinterpret_cast<uint8_t*>(&blob[0]), blob.size(), &written) == NASDQN_OK);
  // q_values reads the exported network too.
  const float obs[3] = {0.8f, 0.6f, -1.5f};
  float q_trainer[3];
  REQUIRE(nasdqn_trainer_q_values(t, obs, q_trainer) == NASDQN_OK);
  std::vector<unsigned char> pstore(8192);
  nasdqn_policy* p = nullptr;
  REQUIRE(nasdqn_policy_init_blob(pstore.data(), pstore.size(), reinterpret_cast<const uint8_t*>(blob.data()),
                                  blob.size(), &p) == NASDQN_OK);
  float q_policy[3];
  uint32_t action = 0;
  REQUIRE(nasdqn_policy_act(p, obs, &action, q_policy) == NASDQN_OK);
  CHECK(std::memcmp(q_policy, q_trainer, sizeof q_policy) == 0);
  return blob;
}

}  // namespace

TEST_CASE("after a final switch, the C API exports the network the app writes, byte for byte") {
  // The first seed whose update after the final episode switches.
  std::uint64_t seed = 0;
  std::string dir, stem;
  bool final_switch = false;
  for (std::uint64_t s = 1; s <= 40 && !final_switch; ++s) {
    seed = s;
    dir = scratch_dir("c_api_deploys_nas");
    const Outcome o = run_cli(train_args("nas", seed, dir, ""));
    INFO(o.err);
    REQUIRE(o.exit_code == 0);
    stem = nasdqn_app::run_stem("nas", static_cast<unsigned>(seed));
    final_switch = slurp(dir + "/runs/" + stem + "-run.json").find("\"final_switch\": true") != std::string::npos;
  }
  REQUIRE(final_switch);
  const std::string blob = c_blob(c_config(NASDQN_AGENT_NAS, seed));
  CHECK(slurp(nasdqn_app::policy_path(dir, stem)) == blob);
  // The online network is another one: the post-update policy differs.
  CHECK(slurp(nasdqn_app::post_update_policy_path(dir, stem)) != blob);
}

TEST_CASE("grow with deploy.smallest_within: the C API exports the kept network the app deploys") {
  nasdqn_trainer_config c = c_config(NASDQN_AGENT_GROW, 3);
  c.deploy_smallest_within = 100.0f;  // the smallest kept network: not the online one after a growth
  const std::string blob = c_blob(c);
  const std::string dir = scratch_dir("c_api_deploys_grow");
  const Outcome o = run_cli(train_args("grow", 3, dir, "--set deploy.smallest_within=100"));
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  const std::string stem = nasdqn_app::run_stem("grow", 3);
  const std::string run_json = slurp(dir + "/runs/" + stem + "-run.json");
  CHECK(run_json.find("\"deployed_arch\": \"1x8-relu\"") != std::string::npos);
  CHECK(run_json.find("\"final_arch\": \"1x8-relu\"") == std::string::npos);  // it grew
  CHECK(slurp(nasdqn_app::policy_path(dir, stem)) == blob);
  CHECK(slurp(nasdqn_app::kept_policy_path(dir, stem, 0)) == blob);
}
