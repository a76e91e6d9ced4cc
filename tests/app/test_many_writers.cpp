// Many `nasdqn train` jobs started at the same instant into one directory
// (the cluster mode of apps/README.md) all succeed, and a second job for a run that
// is already running refuses instead of interleaving rows, without a killed
// holder ever blocking the run for good.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "crash_harness.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

const char* const kJobAgents[] = {"nas", "small", "random", "medium"};

// A shell line that starts `jobs` train jobs, each spinning until the file
// "go" exists, so that they all leave the gate within microseconds.
std::string gated_jobs(const std::string& dir, unsigned jobs) {
  std::string script = "cd '" + dir + "' || exit 1; ";
  for (unsigned k = 0; k < jobs; ++k) {
    const std::string agent = kJobAgents[k % 4];
    const std::string seed = std::to_string(1 + k / 4);
    script += "( until [ -e go ]; do :; done; '" + std::string(NASDQN_APP_BINARY) + "' train --agent " + agent +
              " --seed " + seed + " " + crash_run_options() + " --out shared >job" + std::to_string(k) +
              ".log 2>&1; echo $? >job" + std::to_string(k) + ".rc ) & ";
  }
  return script + "sleep 0.3; touch go; wait";
}

}  // namespace

TEST_CASE("eight train jobs started at one instant into one directory all finish") {
  constexpr unsigned kJobs = 8;
  // Rounds: the race this guards against (one of eight jobs failing to
  // rename a shared config.json.tmp) does not fire every time.
  for (int round = 0; round < 3; ++round) {
    CAPTURE(round);
    const std::string dir = scratch_dir("many_writers");
    REQUIRE(std::system(gated_jobs(dir, kJobs).c_str()) == 0);
    for (unsigned k = 0; k < kJobs; ++k) {
      CAPTURE(k);
      CAPTURE(slurp(dir + "/job" + std::to_string(k) + ".log"));
      CHECK(slurp(dir + "/job" + std::to_string(k) + ".rc") == "0\n");
    }
    CHECK(leftover_temps(dir + "/shared").empty());
    // Every job's parameters are the one config.json, and the runs are those
    // a lone job writes.
    const Outcome lone = run_cli(std::string("train --agent small --seed 2 ") + crash_run_options() + " --out lone",
                                 dir);
    REQUIRE(lone.exit_code == 0);
    CHECK(slurp(dir + "/shared/config.json") == slurp(dir + "/lone/config.json"));
    CHECK(without_last_column(slurp(dir + "/shared/runs/small-seed2.csv")) ==
          without_last_column(slurp(dir + "/lone/runs/small-seed2.csv")));
    const Outcome report = run_cli("report shared", dir);
    CHECK(report.exit_code == 0);
    CHECK(contains(slurp(dir + "/shared/summary.csv"), "medium"));
  }
}

TEST_CASE("a second train of a running run refuses; a killed holder leaves no lock behind") {
  const std::string dir = scratch_dir("run_lock");
  const std::string run = "train --agent small --seed 1 --episodes 100000 --set env.horizon=40 --out d";
  const std::string cmd = "cd '" + dir + "' && exec '" + std::string(NASDQN_APP_BINARY) + "' " + run +
                          " >first.log 2>&1 </dev/null";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Running once its episodes file has a row.
  const std::string csv = dir + "/d/runs/small-seed1.csv";
  for (int k = 0; k < 50000; ++k) {
    const std::string text = slurp(csv);
    if (std::count(text.begin(), text.end(), '\n') >= 2) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  const std::string rows_before = slurp(csv);
  REQUIRE(!rows_before.empty());

  for (const char* extra : {"", " --force", " --resume"}) {
    CAPTURE(extra);
    const Outcome second = run_cli(run + extra, dir);
    CHECK(second.exit_code == 2);
    CHECK(contains(second.err, "small-seed1 is being run by pid " + std::to_string(pid)));
    CHECK(contains(second.err, "d/checkpoints/small-seed1.lock"));
  }
  // The first run went on undisturbed: its file only grew.
  const std::string rows_after = slurp(csv);
  CHECK(rows_after.compare(0, rows_before.size(), rows_before) == 0);

  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  // The kernel dropped the dead holder's lock: the run can be taken over.
  const Outcome after = run_cli("train --agent small --seed 1 --episodes 5 --set env.horizon=40 --out d --force", dir);
  CAPTURE(after.err);
  CHECK(after.exit_code == 0);
}
