// The grow agent through the host program: bad grow and deploy values
// refused with one line and nothing written; a run's decisions.csv carries
// each check; run.json names the deployed network and every kept one;
// export --smallest-within picks what deploy.smallest_within deploys;
// footprint --agent grow prints the kept networks; evaluate prints the
// start range it uses.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "cli_harness.h"
#include "json_text.h"
#include "common/run_files.h"

using namespace nasdqn_app_test;
namespace fs = std::filesystem;

namespace {

// 8 episodes of 30 steps, a check every 2 episodes, every check a plateau:
// it climbs 2x32 -> 2x64 -> 3x64 and is checked once more after the end.
const char* const kTinyGrow =
    "--episodes 8 --set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=8 "
    "--set dqn.replay_capacity=300 --set grow.interval=2 --set grow.patience=0 --set grow.plateau_tolerance=0 "
    "--set grow.eval_episodes=3 --set grow.ladder=2x32-relu,2x64-relu,3x64-relu";


}  // namespace

TEST_CASE("bad grow and deploy values: one line, exit code 2, nothing written") {
  const std::string dir = scratch_dir("grow_bad_input");
  const char* const cases[] = {
      "train --agent grow --seed 1 --set grow.ladder=2x32-tanh,3x32-tanh --out out",     // tanh deepening
      "train --agent grow --seed 1 --set grow.ladder=3x64-relu,2x64-relu --out out",     // shrinks
      "train --agent grow --seed 1 --set grow.ladder=2x64-relu,2x64-relu --out out",     // no growth
      "train --agent grow --seed 1 --set grow.ladder=2x32-relu,2x64-tanh --out out",     // activation change
      "train --agent grow --seed 1 --set grow.ladder=2x32 --out out",                    // malformed
      "train --agent grow --seed 1 --set grow.ladder= --out out",
      "train --agent grow --seed 1 --set grow.plateau_tolerance=-0.1 --out out",
      "train --agent grow --seed 1 --set grow.plateau_tolerance=nan --out out",
      "train --agent grow --seed 1 --set deploy.smallest_within=101 --out out",
      "train --agent grow --seed 1 --set deploy.smallest_within=-1 --out out",
      "train --agent grow --seed 1 --set grow.eval_episodes=0 --out out",
      "run --agents grow --seeds 1 --set grow.patience=99 --out out",
      "footprint --agent bogus",
      "export --run out/runs/grow-seed1 --format blob --out x --smallest-within 0",
      "export --run out/runs/grow-seed1 --format blob --out x --smallest-within 150",
  };
  for (const char* args : cases) {
    CAPTURE(args);
    const Outcome o = run_cli(args, dir);
    CHECK(o.exit_code == 2);
    CHECK(line_count(o.err) == 1);
    CHECK(o.err.rfind("nasdqn", 0) == 0);
    CHECK_FALSE(fs::exists(dir + "/out"));
  }
}

TEST_CASE("a grow run records its checks, its kept networks and what it deployed") {
  const std::string dir = scratch_dir("grow_run");
  const Outcome o = run_cli(std::string("train --agent grow --seed 2 ") + kTinyGrow + " --out out", dir);
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  const std::string stem = "grow-seed2";
  const std::string decisions = slurp(nasdqn_app::decisions_csv_path(dir + "/out", stem));
  std::istringstream in(decisions);
  std::string header, row;
  std::getline(in, header);
  CHECK(header == nasdqn_app::kDecisionCsvHeader);
  // The grow columns by name: other agents' columns follow them.
  auto fields_of = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    return f;
  };
  const std::vector<std::string> names = fields_of(header);
  auto column = [&](const char* name) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) return k;
    }
    FAIL("no column " << name);
    return std::size_t{0};
  };
  const std::size_t grow_check = column("grow_check"), grew_column = column("grew");
  int rows = 0, grew = 0;
  while (std::getline(in, row)) {
    rows += 1;
    const std::vector<std::string> f = fields_of(row);
    REQUIRE(f.size() == names.size());
    CHECK(f[grow_check] == "1");
    CHECK(f[column("race_check")] == "0");
    grew += f[grew_column] == "1";
  }
  CHECK(rows == 4);  // episodes 2, 4, 6, 8
  CHECK(grew == 2);  // 2x32 -> 2x64 -> 3x64, then the ladder ends
  const std::string run_json = nasdqn_app::run_json_path(dir + "/out", stem);
  CHECK(json_text(run_json, "deployed_arch") == "3x64-relu");
  CHECK(json_text(run_json, "final_arch") == "3x64-relu");
  CHECK(json_text(run_json, "kept_archs") == "2x32-relu;2x64-relu;3x64-relu");
  CHECK(json_text(run_json, "kept_macs") == "1216;4480;8576");
  CHECK(json_text(run_json, "interval") == "2");
  for (unsigned k = 0; k < 3; ++k) CHECK(fs::exists(nasdqn_app::kept_policy_path(dir + "/out", stem, k)));

  // export --smallest-within 100 takes the smallest kept network, which is
  // exactly the file deploy.smallest_within=100 would have deployed.
  const Outcome e = run_cli("export --run out/runs/" + stem + " --format blob --out small.blob --smallest-within 100", dir);
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  CHECK(e.err.find("2x32-relu") != std::string::npos);
  CHECK(slurp(dir + "/small.blob") == slurp(nasdqn_app::kept_policy_path(dir + "/out", stem, 0)));
  const Outcome again = run_cli(std::string("train --agent grow --seed 2 ") + kTinyGrow +
                                    " --set deploy.smallest_within=100 --out within",
                                dir);
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  CHECK(slurp(nasdqn_app::policy_path(dir + "/within", stem)) == slurp(dir + "/small.blob"));

  // A run that is not grow has nothing to choose from.
  REQUIRE(run_cli("train --agent small --seed 1 --episodes 2 --set env.horizon=30 --set dqn.learning_starts=40 "
                  "--set dqn.batch_size=8 --set dqn.replay_capacity=300 --out fixed",
                  dir)
              .exit_code == 0);
  const Outcome none = run_cli("export --run fixed/runs/small-seed1 --format blob --out n.blob --smallest-within 5", dir);
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("kept no networks") != std::string::npos);
}

TEST_CASE("footprint --agent grow adds the kept networks; evaluate prints its start range") {
  const Outcome grow = run_cli("footprint --agent grow");
  REQUIRE(grow.exit_code == 0);
  CHECK(grow.out.find("kept networks") != std::string::npos);
  const Outcome nas = run_cli("footprint --agent nas");
  REQUIRE(nas.exit_code == 0);
  CHECK(nas.out.find("kept networks") == std::string::npos);

  const std::string dir = scratch_dir("grow_evaluate");
  REQUIRE(run_cli(std::string("train --agent grow --seed 2 ") + kTinyGrow + " --out out", dir).exit_code == 0);
  const Outcome e = run_cli("evaluate --policy out/policies/grow-seed2.policy --episodes 2 --set env.init_theta=0.5", dir);
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  CHECK(e.out.find("start: theta0 ~ U(-0.5, 0.5) rad, omega0 ~ U(-0.1, 0.1) rad/s") != std::string::npos);
}
