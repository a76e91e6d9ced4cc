// The `nasdqn` command line: every bad-input case is one line, exit 2 and
// nothing written; simulate prints the plant's steps; runs are reproducible;
// an interrupted run resumes to exactly the uninterrupted result.
#include <doctest/doctest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "cli_harness.h"

using namespace nasdqn_app_test;
namespace fs = std::filesystem;

namespace {
// A tiny but complete experiment: short horizon, small replay.
const char* const kTiny =
    "--episodes 6 --interval 2 --set env.horizon=30 --set dqn.learning_starts=40 "
    "--set dqn.batch_size=8 --set dqn.replay_capacity=200";
}  // namespace

TEST_CASE("bad input: one line naming the problem, exit code 2, nothing written") {
  const std::string dir = scratch_dir("bad_input");
  const std::string out = dir + "/out";
  const char* const cases[] = {
      "frobnicate",
      "run --agents nas,bogus --out out",
      "run --episodes 0 --out out",
      "run --episodes -3 --out out",
      "run --episodes 12x --out out",
      "run --seeds 0 --out out",
      "run --seeds 1,,2 --out out",
      "run --seeds 1,1 --out out",
      "run --jobs 0 --out out",
      "run --interval 0 --out out",
      "run --set dqn.nonsense=3 --out out",
      "run --set dqn.gamma=abc --out out",
      "run --set dqn.gamma=1.5 --out out",
      "run --set dqn.replay_capacity=0 --out out",
      "run --agents --out out",
      "run --whatever --out out",
      "train --agent nas --out out",
      "train --seed 1 --out out",
      "train --agent nas --seed 1",
      "simulate --theta0 0 --omega0 0 --actions 0,3",
      "simulate --theta0 x --omega0 0 --actions 0",
      "simulate --theta0 0 --omega0 0",
      "bench --seconds -1",
      "report",
      "selftest extra",
  };
  for (const char* args : cases) {
    CAPTURE(args);
    const Outcome o = run_cli(args, dir);
    CHECK(o.exit_code == 2);
    CHECK(line_count(o.err) == 1);
    CHECK(o.err.rfind("nasdqn", 0) == 0);
    CHECK(!fs::exists(out));
  }
  // An unwritable output directory.
  fs::create_directories(dir + "/locked");
  fs::permissions(dir + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {  // root ignores permissions
    const Outcome o = run_cli("run --agents small --seeds 1 --out locked/x", dir);
    CHECK(o.exit_code == 2);
    CHECK(line_count(o.err) == 1);
  }
  fs::permissions(dir + "/locked", fs::perms::owner_all);
  const Outcome file_as_dir = run_cli("run --agents small --seeds 1 --out .stdout", dir);
  CHECK(file_as_dir.exit_code == 2);
}

TEST_CASE("--help works on every subcommand") {
  for (const char* cmd : {"run", "train", "report", "simulate", "selftest", "bench", "footprint", "params", "act"}) {
    CAPTURE(cmd);
    const Outcome o = run_cli(std::string(cmd) + " --help");
    CHECK(o.exit_code == 0);
    CHECK(o.out.find("usage") != std::string::npos);
  }
  CHECK(run_cli("--help").exit_code == 0);
}

TEST_CASE("simulate prints the state before each action, then the final state") {
  const Outcome o = run_cli("simulate --theta0 0.1 --omega0 0 --actions 2,1,0");
  REQUIRE(o.exit_code == 0);
  std::stringstream ss(o.out);
  std::string header, row;
  std::getline(ss, header);
  CHECK(header == "t,theta,omega,action,reward");
  std::vector<std::vector<double>> rows;
  while (std::getline(ss, row)) {
    std::vector<double> v;
    std::stringstream fields(row);
    std::string f;
    while (std::getline(fields, f, ',')) v.push_back(f.empty() ? NAN : std::stod(f));
    rows.push_back(v);
  }
  REQUIRE(rows.size() == 4u);
  // By hand, in double: omega1 = (9.8 sin 0.1 + 2) * 0.02, theta1 = 0.1 + omega1 * 0.02, ...
  double theta = 0.1, omega = 0;
  const int actions[] = {2, 1, 0};
  for (int t = 0; t < 3; ++t) {
    CHECK(rows[t][0] == t);
    CHECK(rows[t][1] == doctest::Approx(theta).epsilon(1e-6));
    CHECK(rows[t][2] == doctest::Approx(omega).epsilon(1e-5));
    CHECK(rows[t][3] == actions[t]);
    const double tau = (actions[t] - 1) * 2.0;
    CHECK(rows[t][4] == doctest::Approx(std::cos(theta) - 0.001 * tau * tau).epsilon(1e-6));
    omega = omega + (9.8 * std::sin(theta) + tau) * 0.02;
    theta = theta + omega * 0.02;
  }
  CHECK(rows[3][1] == doctest::Approx(theta).epsilon(1e-6));
  CHECK(std::isnan(rows[3][3]));
}

TEST_CASE("selftest prints the golden hash and passes") {
  const Outcome o = run_cli("selftest");
  CHECK(o.exit_code == 0);
  CHECK(o.out.rfind("golden: ", 0) == 0);
  CHECK(o.out.size() == std::string("golden: ").size() + 16 + 1);
}

TEST_CASE("two runs with the same arguments give identical CSVs apart from wall_ms") {
  const std::string dir = scratch_dir("repeat");
  const std::string args = std::string("run --agents nas,small --seeds 2 ") + kTiny + " --jobs 2 --out ";
  REQUIRE(run_cli(args + "a", dir).exit_code == 0);
  REQUIRE(run_cli(args + "b", dir).exit_code == 0);
  for (const char* stem : {"nas-seed1", "nas-seed2", "small-seed1", "small-seed2"}) {
    CAPTURE(stem);
    const std::string a = slurp(dir + "/a/runs/" + stem + ".csv");
    REQUIRE(line_count(a) == 7);
    CHECK(without_last_column(a) == without_last_column(slurp(dir + "/b/runs/" + stem + ".csv")));
    CHECK(slurp(dir + "/a/runs/" + stem + "-decisions.csv") == slurp(dir + "/b/runs/" + stem + "-decisions.csv"));
  }
  CHECK(fs::exists(dir + "/a/report.html"));
  CHECK(fs::exists(dir + "/a/config.json"));
  // Re-running into a directory with runs is refused without --force.
  const Outcome again = run_cli(args + "a", dir);
  CHECK(again.exit_code == 2);
  CHECK(run_cli(args + "a --force", dir).exit_code == 0);
}

TEST_CASE("SIGINT mid-run, then --resume: the runs equal an uninterrupted run") {
  const std::string dir = scratch_dir("resume");
  // A small space keeps this fast at -O0; two runs in parallel, so the
  // signal also stops one of them in the middle of an episode.
  const std::string tiny = "--episodes 12 --interval 3 --set env.horizon=40 --set dqn.learning_starts=60 "
                           "--set dqn.batch_size=16 --set dqn.replay_capacity=300 --set space.layers=1,2 "
                           "--set space.units=8,16 --checkpoint-every 2";
  const std::string args = "run --agents nas,medium --seeds 1 " + tiny + " --jobs 2 --out ";
  REQUIRE(run_cli(args + "straight", dir).exit_code == 0);

  // The same run, sent SIGINT by itself when a run completes episode 5 (the
  // test hook NASDQN_TEST_SIGINT_AT_EPISODE; the signal path is the real one).
  const Outcome cut = run_cli(args + "cut", dir, "NASDQN_TEST_SIGINT_AT_EPISODE=5");
  CHECK(cut.exit_code == 1);
  CHECK(cut.err.find("--resume") != std::string::npos);
  const std::string medium_csv = slurp(dir + "/cut/runs/medium-seed1.csv");
  const std::string nas_csv = slurp(dir + "/cut/runs/nas-seed1.csv");
  CHECK((line_count(medium_csv) < 13 || line_count(nas_csv) < 13));  // really interrupted

  const Outcome resumed = run_cli("run --resume --out cut", dir);
  CHECK(resumed.exit_code == 0);
  for (const char* stem : {"nas-seed1", "medium-seed1"}) {
    CAPTURE(stem);
    const std::string a = slurp(dir + "/straight/runs/" + stem + ".csv");
    CHECK(line_count(a) == 13);
    CHECK(without_last_column(a) == without_last_column(slurp(dir + "/cut/runs/" + stem + ".csv")));
    CHECK(slurp(dir + "/straight/runs/" + stem + "-decisions.csv") ==
          slurp(dir + "/cut/runs/" + stem + "-decisions.csv"));
  }
  // Resuming a finished experiment changes nothing.
  const std::string before = slurp(dir + "/cut/runs/nas-seed1.csv");
  CHECK(run_cli("run --resume --out cut", dir).exit_code == 0);
  CHECK(slurp(dir + "/cut/runs/nas-seed1.csv") == before);
}

TEST_CASE("an external SIGINT also stops, checkpoints and resumes exactly") {
  const std::string dir = scratch_dir("resume_kill");
  const std::string tiny = "--episodes 400 --interval 100 --set env.horizon=20 --set dqn.learning_starts=30 "
                           "--set dqn.batch_size=8 --set dqn.replay_capacity=200 --checkpoint-every 50";
  const std::string args = "run --agents small --seeds 1 " + tiny + " --out ";
  REQUIRE(run_cli(args + "straight", dir).exit_code == 0);
  const std::string cmd = "cd '" + dir + "' && exec '" + std::string(NASDQN_APP_BINARY) + "' " + args +
                          "cut >cut.out 2>cut.err </dev/null";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const std::string csv = dir + "/cut/runs/small-seed1.csv";
  for (int k = 0; k < 20000 && line_count(slurp(csv)) < 3; ++k) std::this_thread::sleep_for(std::chrono::microseconds(200));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  // On a fast machine the run may finish before the signal lands; then
  // there is nothing to resume and the files must already be complete.
  if (WEXITSTATUS(status) == 1) {
    CHECK(slurp(dir + "/cut.err").find("--resume") != std::string::npos);
    CHECK(run_cli("run --resume --out cut", dir).exit_code == 0);
  } else {
    CHECK(WEXITSTATUS(status) == 0);
  }
  CHECK(without_last_column(slurp(dir + "/straight/runs/small-seed1.csv")) == without_last_column(slurp(csv)));
  CHECK(slurp(dir + "/straight/runs/small-seed1-decisions.csv") == slurp(dir + "/cut/runs/small-seed1-decisions.csv"));
}

TEST_CASE("a corrupt checkpoint is refused on resume, naming the file, and nothing is overwritten") {
  const std::string dir = scratch_dir("corrupt");
  const std::string args = std::string("run --agents small --seeds 1 ") + kTiny + " --out x";
  REQUIRE(run_cli(args, dir).exit_code == 0);
  // Mark the run unfinished and damage its checkpoint.
  const std::string json = dir + "/x/runs/small-seed1-run.json";
  std::string text = slurp(json);
  text.replace(text.find("\"finished\": true"), 16, "\"finished\": false");
  std::ofstream(json) << text;
  const std::string ckpt = dir + "/x/checkpoints/small-seed1.ckpt";
  std::string bytes = slurp(ckpt);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  std::ofstream(ckpt, std::ios::binary) << bytes;
  const std::string csv_before = slurp(dir + "/x/runs/small-seed1.csv");
  const Outcome o = run_cli("run --resume --out x", dir);
  CHECK(o.exit_code == 2);
  CHECK(o.err.find("small-seed1.ckpt") != std::string::npos);
  CHECK(o.err.find("CRC") != std::string::npos);
  CHECK(slurp(dir + "/x/runs/small-seed1.csv") == csv_before);
  CHECK(slurp(ckpt) == bytes);
}

TEST_CASE("train: one run per invocation; jobs of one sweep share a directory") {
  const std::string dir = scratch_dir("train");
  const std::string common = std::string(" ") + kTiny + " --out sweep";
  REQUIRE(run_cli("train --agent nas --seed 4" + common, dir).exit_code == 0);
  REQUIRE(run_cli("train --agent small --seed 4" + common, dir).exit_code == 0);
  CHECK(fs::exists(dir + "/sweep/runs/nas-seed4.csv"));
  CHECK(fs::exists(dir + "/sweep/runs/small-seed4.csv"));
  // Different parameters into the same directory are refused.
  CHECK(run_cli("train --agent random --seed 4 --episodes 7 --out sweep", dir).exit_code == 2);
  CHECK(run_cli("report sweep", dir).exit_code == 0);
  CHECK(fs::exists(dir + "/sweep/summary.csv"));
}

TEST_CASE("simulate --plant cartpole prints observation, action, reward, terminated, truncated; bad input refused") {
  const Outcome o = run_cli("simulate --plant cartpole --state 0,0,0.01,0 --actions 1,0,1");
  REQUIRE(o.exit_code == 0);
  std::stringstream ss(o.out);
  std::string line;
  std::getline(ss, line);
  CHECK(line == "t,x,x_dot,theta,theta_dot,action,reward,terminated,truncated");
  std::getline(ss, line);
  CHECK(line == "0,0,0,0.00999999978,0,1,1,0,0");
  std::getline(ss, line);
  // One explicit Euler step of Gymnasium's equations from theta = 0.01 with
  // +10 N: x_dot = 0.02 x_acc, theta_dot = 0.02 theta_acc, positions unmoved.
  CHECK(line.compare(0, 6, "1,0,0.") == 0);
  std::getline(ss, line);
  std::getline(ss, line);
  CHECK(line.compare(0, 2, "3,") == 0);
  CHECK(line.substr(line.size() - 4) == ",,,,");
  for (const char* bad : {"simulate --plant cartpole --state 0,0,0 --actions 1",            // 3 values for 4
                          "simulate --plant cartpole --state 0,0,0,0 --actions 2",          // 2 actions
                          "simulate --plant cartpole --state 0,0,nan,0 --actions 1",        // not finite
                          "simulate --plant cartpole --state 9,0,0,0 --actions 1",          // beyond the box
                          "simulate --plant cart --state 0,0,0,0 --actions 1",              // unknown plant
                          "simulate --plant cartpole --state 0,0,0,0",                      // no actions
                          "simulate --plant cartpole --theta0 0 --state 0,0,0,0 --actions 1",
                          "simulate --plant cartpole --state 0,0,0.2,2 --actions 1,1,1,1,1,1,1,1"}) {  // falls, actions left
    CAPTURE(bad);
    const Outcome r = run_cli(bad);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(!r.err.empty());
  }
}

TEST_CASE("a cartpole study records its plant and CartPole's parameters; a pendulum run's config.json has neither") {
  const std::string dir = std::string(NASDQN_TEST_TMP) + "/cartpole_study";
  const Outcome o = run_cli("study --scenarios cartpole --agents small --seeds 1 --episodes 5 --interval 5 --out " +
                            dir + " --force");
  REQUIRE(o.exit_code == 0);
  std::ifstream in(dir + "/cartpole/config.json");
  std::stringstream config;
  config << in.rdbuf();
  CHECK(config.str().find("\"plant\": \"cartpole\"") != std::string::npos);
  CHECK(config.str().find("\"cartpole.horizon\": 500") != std::string::npos);
  CHECK(config.str().find("\"dqn.learning_rate\": 0.00999999978") != std::string::npos);
  CHECK(config.str().find("\"dqn.bootstrap_on_time_limit\": true") != std::string::npos);
  const std::string pendulum = std::string(NASDQN_TEST_TMP) + "/pendulum_run";
  REQUIRE(run_cli("run --agents small --seeds 1 --episodes 2 --interval 1 --out " + pendulum + " --force").exit_code ==
          0);
  std::ifstream pin(pendulum + "/config.json");
  std::stringstream pconfig;
  pconfig << pin.rdbuf();
  CHECK(pconfig.str().find("plant") == std::string::npos);
  CHECK(pconfig.str().find("cartpole.") == std::string::npos);
  // The study's --set may not name the plant: the scenario does.
  CHECK(run_cli("study --scenarios cartpole --set plant=pendulum --agents small --seeds 1 --episodes 2 --out " + dir +
                " --force")
            .exit_code == 2);
}
