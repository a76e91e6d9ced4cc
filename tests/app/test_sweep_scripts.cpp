// tools/sweep-slurm.sbatch takes a study's agents, seeds, episodes,
// interval and parameters from the environment and maps array tasks onto
// agent x seed; here its tasks run without Slurm (SLURM_ARRAY_TASK_ID set
// by hand), which is all a task sees of Slurm.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>

#include "crash_harness.h"

using namespace nasdqn_app_test;

namespace {

int run_task(const std::string& dir, const std::string& env, int task) {
  const std::string cmd = "cd '" + dir + "' && " + env + " SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                          " NASDQN_BIN='" + NASDQN_APP_BINARY + "' bash '" + NASDQN_SOURCE_DIR +
                          "/tools/sweep-slurm.sbatch' >task" + std::to_string(task) + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("sweep-slurm.sbatch: one task per agent x seed of the study it is given") {
  const std::string dir = scratch_dir("sweep_slurm");
  const std::string study = "AGENTS=nas,small SEEDS=2 EPISODES=6 INTERVAL=2 OUT=out "
                            "SET='env.horizon=30 dqn.learning_starts=40 dqn.batch_size=8 dqn.replay_capacity=200'";
  const std::string range = "cd '" + dir + "' && " + study + " bash '" + NASDQN_SOURCE_DIR +
                            "/tools/sweep-slurm.sbatch' --array >range.txt";
  REQUIRE(std::system(range.c_str()) == 0);
  CHECK(slurp(dir + "/range.txt") == "0-3\n");
  for (int task = 0; task < 4; ++task) {
    CAPTURE(task);
    CHECK(run_task(dir, study, task) == 0);
  }
  for (const std::string stem : {"nas-seed1", "nas-seed2", "small-seed1", "small-seed2"}) {
    CAPTURE(stem);
    const std::string csv = slurp(dir + "/out/runs/" + stem + ".csv");
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);  // header + 6 episodes
  }
  CHECK(contains(slurp(dir + "/out/config.json"), "\"env.horizon\": 30"));
  // A resubmitted task of a finished run changes nothing.
  const std::string before = slurp(dir + "/out/runs/nas-seed2.csv");
  CHECK(run_task(dir, study, 1) == 0);
  CHECK(slurp(dir + "/out/runs/nas-seed2.csv") == before);
  // An array that does not fit the study, and a task beyond it, are refused.
  CHECK(run_task(dir, study + " SLURM_ARRAY_TASK_MAX=14", 0) == 2);
  CHECK(contains(slurp(dir + "/task0.log"), "need 0-3"));
  CHECK(run_task(dir, study, 4) == 2);
  // An explicit seed list.
  CHECK(run_task(dir, "AGENTS=small SEEDS=7,9 EPISODES=6 INTERVAL=2 OUT=out2", 1) == 0);
  CHECK(std::filesystem::exists(dir + "/out2/runs/small-seed9.csv"));
}
