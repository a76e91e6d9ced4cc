// `nasdqn study`: the scenario x agent x seed grid, its bad input, its
// resume, and --print-jobs lines that reproduce the study's runs exactly.
#include <filesystem>
#include <sstream>
#include <vector>

#include "crash_harness.h"
#include "text_files.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

const char* const kTinyStudy =
    "--scenarios balance,recover --agents nas,small --seeds 2 --episodes 6 --interval 2 "
    "--set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=8 --set dqn.replay_capacity=200 "
    "--checkpoint-every 2 --jobs 1";

// The study's CSV quotes no field here (names and numbers only).
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at; (at = line.find(',', from)) != std::string::npos; from = at + 1) out.push_back(line.substr(from, at - from));
  out.push_back(line.substr(from));
  return out;
}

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
  CHECK(contains(unknown.err, "unknown scenario 'upside' (balance, recover, swingup, cartpole, mountaincar, acrobot)"));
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
  CHECK(row.rfind("scenario,agent,runs,optimal,threshold,reached,final_mean,final_ci_lo,final_ci_hi,final_iqm,", 0) ==
        0);
  const std::vector<std::string> header = split_csv_line(row);
  const auto column = [&](const char* name) {
    const std::size_t at = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    REQUIRE(at < header.size());
    return at;
  };
  while (std::getline(rows, row)) {
    CAPTURE(row);
    const std::vector<std::string> f = split_csv_line(row);
    REQUIRE(f.size() == header.size());
    const double optimal = std::stod(f[column("optimal")]), final_mean = std::stod(f[column("final_mean")]),
                 pct = std::stod(f[column("final_pct_optimal")]);
    // Horizon 30: at most 30 reward per episode, and no agent beats the optimum.
    CHECK(optimal > 0.0);
    CHECK(optimal <= 30.0);
    CHECK(final_mean <= optimal * 1.005);
    // Horizon 30 is not the paper's pendulum, so episodes to threshold is
    // judged at 75% of the scenario's optimum, in the scenario's own report
    // as in the study's (the paper's 150 is out of reach in 30 steps).
    CHECK(std::stod(f[column("threshold")]) == doctest::Approx(0.75 * optimal).epsilon(1e-6));
    CHECK(pct == doctest::Approx(100.0 * final_mean / optimal).epsilon(1e-6));
    const std::string threshold = "\"threshold\": ";
    const std::string json = slurp(dir + "/s/" + f[column("scenario")] + "/summary.json");
    const std::size_t at = json.find(threshold);
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(json.substr(at + threshold.size())) == doctest::Approx(0.75 * optimal).epsilon(1e-6));
    CHECK(contains(slurp(dir + "/s/" + f[column("scenario")] + "/summary.md"),
                   "is 75% of this pendulum's optimal mean return"));
  }
  CHECK(contains(slurp(dir + "/s/study.md"), "## Scenario `recover`"));
  CHECK(contains(slurp(dir + "/s/study.html"), "<h2>Scenario balance</h2>"));
  CHECK(contains(slurp(dir + "/s/study.html"), "preserve+distill") == false);  // no nas-fp agent here
  CHECK(contains(slurp(dir + "/s/study.md"), "No pair to compare"));  // nas and small form no named pair
  CHECK(fs::exists(dir + "/s/figures/performance_profile_balance.svg"));
  CHECK(fs::exists(dir + "/s/figures/performance_profile_recover.svg"));

  // Without its runs, each scenario's config.json and summary.json rebuild
  // the same study report, byte for byte (how the committed reference
  // study is rebuilt); the report.html beside them is what it links to.
  for (const std::string scenario : {"balance", "recover"}) {
    fs::create_directories(dir + "/s2/" + scenario);
    for (const char* file : {"config.json", "summary.json", "report.html"}) {
      fs::copy_file(dir + "/s/" + scenario + "/" + file, dir + "/s2/" + scenario + "/" + file);
    }
  }
  // A scenario begun but without a run file yet is left out.
  fs::create_directories(dir + "/s2/swingup/runs");
  const Outcome rebuilt = run_cli("report --study s2", dir);
  CAPTURE(rebuilt.err);
  REQUIRE(rebuilt.exit_code == 0);
  for (const char* file : {"study.md", "study.csv", "study.html", "figures/performance_profile_recover.svg"}) {
    CAPTURE(file);
    CHECK(slurp(dir + "/s2/" + file) == slurp(dir + "/s/" + file));
  }
  // Where a scenario's report.html is not kept, the study links its summary.md.
  fs::remove(dir + "/s2/balance/report.html");
  REQUIRE(run_cli("report --study s2", dir).exit_code == 0);
  CHECK(contains(slurp(dir + "/s2/study.md"), "full report: `balance/summary.md`"));
  CHECK(contains(slurp(dir + "/s2/study.md"), "full report: `recover/report.html`"));
  CHECK(contains(slurp(dir + "/s2/study.html"), "<a href=\"balance/summary.md\">"));
  // A summary judged at another threshold than the rule gives is refused.
  const std::string json = slurp(dir + "/s2/recover/summary.json");
  const std::size_t at = json.find("\"threshold\": ");
  REQUIRE(at != std::string::npos);
  std::string other_threshold = json;
  other_threshold.replace(at, json.find(',', at) - at, "\"threshold\": 150");
  write_text(dir + "/s2/recover/summary.json", other_threshold);
  const Outcome refused = run_cli("report --study s2", dir);
  CHECK(refused.exit_code == 2);
  CHECK(contains(refused.err, "judged episodes to threshold at 150"));
  write_text(dir + "/s2/recover/summary.json", "{\"parameters\": {}, \"runs\": []}");
  const Outcome broken = run_cli("report --study s2", dir);
  CHECK(broken.exit_code == 2);
  CHECK(contains(broken.err, "summary.json: parameters: \"final_window\" is missing"));
  CHECK(run_cli("report --study nowhere", dir).exit_code == 2);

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
