// A run whose learner diverges, through the host program: it stops within
// the episode of the first non-finite value with exit status 1 and one line
// naming the run, the episode, what went non-finite and the usual causes;
// run.json says so; the checkpoint kept is the last finite one (resuming
// it replays to the same divergence); the report and summary.csv name the
// diverged run; and every episode row carries its mean loss.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "cli_harness.h"
#include "json_text.h"
#include "common/run_files.h"

using namespace nasdqn_app_test;
namespace fs = std::filesystem;

namespace {

const char* const kDiverging =
    "--agent medium --seed 1 --episodes 60 --set dqn.learning_rate=100 --set dqn.grad_clip=1e30 "
    "--set dqn.huber_delta=1e30";

}  // namespace

TEST_CASE("divergence: the run stops at once with one line, and its files say where") {
  const std::string dir = scratch_dir("divergence_cli");
  const Outcome o = run_cli(std::string("train ") + kDiverging + " --checkpoint-every 1 --out d", dir);
  CHECK(o.exit_code == 1);
  CAPTURE(o.err);
  REQUIRE(line_count(o.err) == 1);
  CHECK(o.err.find("nasdqn train: medium-seed1 diverged in episode ") == 0);
  CHECK(o.err.find("the TD error went non-finite") != std::string::npos);
  CHECK(o.err.find("dqn.learning_rate") != std::string::npos);
  CHECK(o.err.find("start a new run with a changed parameter") != std::string::npos);
  CHECK(o.err.find("--resume --out") == std::string::npos);  // no advice that cannot work

  const std::string json = dir + "/d/runs/medium-seed1-run.json";
  CHECK(json_text(json, "diverged") == "true");
  CHECK(json_text(json, "finished") == "false");
  const std::string episode = json_text(json, "diverged_episode");
  CHECK(o.err.find("diverged in episode " + episode + ",") != std::string::npos);
  // Stopped within that episode: the rows end with the one before it.
  const std::string csv = slurp(dir + "/d/runs/medium-seed1.csv");
  CHECK(line_count(csv) == std::stoi(episode));  // header + episodes before it
  CHECK(csv.rfind(nasdqn_app::kEpisodeCsvHeader, 0) == 0);
  CHECK(fs::exists(dir + "/d/checkpoints/medium-seed1.ckpt"));

  // The checkpoint is the state before the divergence: resuming it replays
  // the same run to the same line.
  const Outcome again = run_cli(std::string("train ") + kDiverging + " --checkpoint-every 1 --out d --resume", dir);
  CHECK(again.exit_code == 1);
  CHECK(again.err == o.err);

  const Outcome report = run_cli("report d", dir);
  CHECK(report.exit_code == 0);
  const std::string summary = slurp(dir + "/d/summary.csv");
  CHECK(summary.find(",diverged_episode\n") != std::string::npos);
  CHECK(summary.find("medium,1,") != std::string::npos);
  CHECK(summary.substr(summary.rfind(',') + 1) == episode + "\n");
  CHECK(slurp(dir + "/d/summary.md").find("medium-seed1 diverged in episode " + episode) != std::string::npos);
}

TEST_CASE("divergence: a run that learns writes each episode's mean loss, and finite_check_every is a parameter") {
  const std::string dir = scratch_dir("divergence_loss");
  const Outcome o = run_cli(
      "train --agent small --seed 2 --episodes 4 --set env.horizon=50 --set dqn.learning_starts=60 "
      "--set dqn.finite_check_every=7 --out d",
      dir);
  REQUIRE(o.exit_code == 0);
  const std::string csv = slurp(dir + "/d/runs/small-seed2.csv");
  std::size_t at = csv.find('\n') + 1;
  int rows = 0, with_loss = 0;
  while (at < csv.size()) {
    const std::size_t end = csv.find('\n', at);
    const std::string row = csv.substr(at, end - at);
    // mean_loss is the next-to-last field.
    const std::size_t last = row.rfind(',');
    const std::string loss = row.substr(row.rfind(',', last - 1) + 1, last - row.rfind(',', last - 1) - 1);
    ++rows;
    if (std::stod(loss) > 0.0) ++with_loss;
    at = end + 1;
  }
  CHECK(rows == 4);
  CHECK(with_loss == 3);  // the first episode ends before updates start
  const Outcome bad = run_cli("train --agent small --seed 2 --episodes 4 --set dqn.finite_check_every=0 --out e", dir);
  CHECK(bad.exit_code == 2);
  CHECK(line_count(bad.err) == 1);
  CHECK(bad.err.find("dqn.finite_check_every must be >= 1") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/e"));
}
