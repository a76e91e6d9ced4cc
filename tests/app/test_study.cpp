// `nasdqn study`: the scenario x agent x seed grid, its bad input, its
// resume, and --print-jobs lines that reproduce the study's runs exactly.
#include <filesystem>
#include <sstream>
#include <vector>

#include "crash_harness.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

const char* const kTinyStudy =
    "--scenarios balance,recover --agents nas,small --seeds 2 --episodes 6 --interval 2 "
    "--set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=8 --set dqn.replay_capacity=200 "
    "--checkpoint-every 2 --jobs 1";

std::size_t count_lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("study: bad input is one line, exit 2, nothing written") {
  const std::string dir = scratch_dir("study_bad");
  for (const char* args : {"study --scenarios balance,upside --out s", "study --agents nas,best --out s",
                           "study --seeds 0 --out s", "study --set env.init_theta=1 --out s",
                           "study --episodes 0 --out s", "study --set dqn.gamma=2 --out s", "study --bogus --out s"}) {
    CAPTURE(args);
    const Outcome o = run_cli(args, dir);
    CHECK(o.exit_code == 2);
    CHECK(count_lines(o.err) == 1);
    CHECK(o.err.rfind("nasdqn study: ", 0) == 0);
    CHECK_FALSE(fs::exists(dir + "/s"));
  }
  const Outcome unknown = run_cli("study --scenarios upside --out s", dir);
  CHECK(contains(unknown.err, "unknown scenario 'upside' (balance, recover, swingup)"));
}

TEST_CASE("study: a scenario x agent x seed grid, one run directory per scenario, then the reports") {
  const std::string dir = scratch_dir("study_grid");
  const Outcome o = run_cli(std::string("study ") + kTinyStudy + " --out s", dir);
  CAPTURE(o.err);
  REQUIRE(o.exit_code == 0);
  for (const std::string scenario : {"balance", "recover"}) {
    CAPTURE(scenario);
    CHECK(fs::exists(dir + "/s/" + scenario + "/report.html"));
    for (const std::string stem : {"nas-seed1", "nas-seed2", "small-seed1", "small-seed2"}) {
      CHECK(count_lines(slurp(dir + "/s/" + scenario + "/runs/" + stem + ".csv")) == 7);
    }
  }
  CHECK(contains(slurp(dir + "/s/recover/config.json"), "\"env.init_theta\": 0.5,"));
  CHECK(contains(slurp(dir + "/s/balance/config.json"), "\"env.init_theta\": 0.100000001,"));
  // The scenarios differ in their starts only, so their runs differ.
  CHECK(slurp(dir + "/s/balance/runs/small-seed1.csv") != slurp(dir + "/s/recover/runs/small-seed1.csv"));

  // The study report: one CSV row per scenario x agent, returns also as a
  // percentage of the scenario's optimal return, a performance profile each.
  const std::string csv = slurp(dir + "/s/study.csv");
  CHECK(count_lines(csv) == 1 + 2 * 2);
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);  // header
  CHECK(row.rfind("scenario,agent,runs,optimal,final_mean,final_ci_lo,final_ci_hi,final_pct_optimal,", 0) == 0);
  while (std::getline(rows, row)) {
    CAPTURE(row);
    std::vector<std::string> f;
    std::istringstream cells(row);
    std::string cell;
    while (std::getline(cells, cell, ',')) f.push_back(cell);
    REQUIRE(f.size() >= 8);
    const double optimal = std::stod(f[3]), final_mean = std::stod(f[4]), pct = std::stod(f[7]);
    // Horizon 30: at most 30 reward per episode, and no agent beats the optimum.
    CHECK(optimal > 0.0);
    CHECK(optimal <= 30.0);
    CHECK(final_mean <= optimal * 1.005);
    CHECK(pct == doctest::Approx(100.0 * final_mean / optimal).epsilon(1e-6));
  }
  CHECK(contains(slurp(dir + "/s/study.md"), "## Scenario `recover`"));
  CHECK(contains(slurp(dir + "/s/study.html"), "<h2>Scenario balance</h2>"));
  CHECK(contains(slurp(dir + "/s/study.html"), "preserve+distill") == false);  // no nas-fp agent here
  CHECK(fs::exists(dir + "/s/figures/performance_profile_balance.svg"));
  CHECK(fs::exists(dir + "/s/figures/performance_profile_recover.svg"));

  // A finished study resumed changes nothing; other options are refused.
  const std::string before = slurp(dir + "/s/recover/runs/nas-seed2.csv");
  CHECK(run_cli(std::string("study ") + kTinyStudy + " --out s --resume", dir).exit_code == 0);
  CHECK(slurp(dir + "/s/recover/runs/nas-seed2.csv") == before);
  const Outcome other = run_cli(std::string("study ") + kTinyStudy + " --set dqn.gamma=0.9 --out s --resume", dir);
  CHECK(other.exit_code == 2);
  CHECK(contains(other.err, "holds other parameters than this study's"));
}

TEST_CASE("study: interrupted, then --resume, equals an uninterrupted study") {
  const std::string dir = scratch_dir("study_resume");
  REQUIRE(run_cli(std::string("study ") + kTinyStudy + " --out straight", dir, frozen_env()).exit_code == 0);
  const Outcome cut = run_cli(std::string("study ") + kTinyStudy + " --out cut", dir,
                              frozen_env("NASDQN_TEST_SIGINT_AT_EPISODE=3"));
  CHECK(cut.exit_code == 1);
  CHECK(contains(cut.err, "nasdqn study --resume --out cut"));
  const Outcome resumed = run_cli(std::string("study ") + kTinyStudy + " --out cut --resume", dir, frozen_env());
  CAPTURE(resumed.err);
  CHECK(resumed.exit_code == 0);
  CHECK(first_difference(snapshot(dir + "/straight"), snapshot(dir + "/cut")) == "");
}

TEST_CASE("study --print-jobs: one train line per run that reproduces the study's runs") {
  const std::string dir = scratch_dir("study_jobs");
  const Outcome jobs = run_cli(std::string("study ") + kTinyStudy + " --out s --print-jobs", dir);
  REQUIRE(jobs.exit_code == 0);
  CHECK_FALSE(fs::exists(dir + "/s"));
  CHECK(count_lines(jobs.out) == 8);
  CHECK(contains(jobs.out, "nasdqn train --agent small --seed 2 --episodes 6 --interval 2 --set env.init_theta=0.5 "
                           "--set env.init_omega=0.5 --set env.horizon=30"));
  // Run them (the binary for "nasdqn"), then compare with the study itself.
  std::istringstream lines(jobs.out);
  std::string line;
  while (std::getline(lines, line)) {
    CAPTURE(line);
    REQUIRE(line.rfind("nasdqn train ", 0) == 0);
    const std::string cmd = "cd '" + dir + "' && NASDQN_TEST_FROZEN_MEASUREMENTS=1 '" + NASDQN_APP_BINARY + "' " +
                            line.substr(7) + " >/dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  }
  const std::string study = "study " + std::string(kTinyStudy) + " --out direct";
  REQUIRE(run_cli(study, dir, frozen_env()).exit_code == 0);
  for (const std::string scenario : {"balance", "recover"}) {
    for (const std::string stem : {"nas-seed1", "nas-seed2", "small-seed1", "small-seed2"}) {
      CAPTURE(scenario);
      CAPTURE(stem);
      for (const std::string suffix : {".csv", "-decisions.csv"}) {
        CHECK(slurp(dir + "/s/" + scenario + "/runs/" + stem + suffix) ==
              slurp(dir + "/direct/" + scenario + "/runs/" + stem + suffix));
      }
    }
  }
}
