// The soak: nas-fp (switches that keep what was learned: preserve +
// distillation, replay pruning) for 20,000 episodes, ten times the paper's
// run, on a search space cut to two 2x32 networks so that it takes minutes.
// What it holds over that length:
//   - private memory flat from episode 200 to the end (run.json's samples),
//     and at the end no more than a 2,000-episode run's;
//   - nothing non-finite: the run finishes (the trainer's divergence check
//     would have stopped it), and every episode's return and mean loss is
//     finite;
//   - a kill near the end and a resume give the uninterrupted run's files,
//     byte for byte (wall times aside).
// Label "long": tools/test --full runs it, CI's default does not.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "cli_harness.h"
#include "json_text.h"
#include "report/json_mini.h"

using namespace nasdqn_app_test;

namespace {

// The default checkpoint every 50 episodes, so that the first checkpoint
// write precedes the memory sample after episode 200: with the first one
// after it (every 500), the end was 3 pages (12 KiB) above the sample, the
// same after 2,000 episodes as after 20,000, the one-off high-water mark
// of the first write and no growth with the length.
const char* const kRun =
    "--agent nas-fp --seed 1 --set space.layers=2 --set space.units=32 --set space.activations=relu,leaky_relu";
const std::string kSoak = std::string(kRun) + " --episodes 20000";

// Two 4 KiB pages, plus the rounding of run.json's MiB to 3 decimals
// (each sample off by up to 0.0005 MiB, a difference by up to 0.001).
constexpr double kTwoPagesMiB = 8.0 / 1024.0 + 0.001;

double rss_member(const std::string& json_path, const char* key) {
  nasdqn_app::JsonValue run;
  std::string error;
  REQUIRE(nasdqn_app::parse_json(slurp(json_path), &run, &error));
  double v = -1;
  REQUIRE(nasdqn_app::json_member_number(run, key, &v));
  return v;
}

// Every return and mean_loss (the second and next-to-last fields) finite.
std::size_t finite_rows(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const std::size_t first = line.find(',');
    const std::size_t second = line.find(',', first + 1);
    const std::size_t last = line.rfind(',');
    const std::size_t before_last = line.rfind(',', last - 1);
    const double ret = std::stod(line.substr(first + 1, second - first - 1));
    const double loss = std::stod(line.substr(before_last + 1, last - before_last - 1));
    if (!std::isfinite(ret) || !std::isfinite(loss)) return rows;
    ++rows;
  }
  return rows;
}

}  // namespace

TEST_CASE("soak: 20,000 episodes of nas-fp, memory flat, all finite, a kill at the end resumes exactly") {
  const std::string dir = scratch_dir("soak");
  const Outcome straight = run_cli("train " + kSoak + " --out straight", dir);
  REQUIRE(straight.exit_code == 0);
  const std::string json = dir + "/straight/runs/nas-fp-seed1-run.json";
  CHECK(json_text(json, "finished") == "true");
  CHECK(json_text(json, "episodes_done") == "20000");
  const double early = rss_member(json, "private_rss_mib_early");
  const double end = rss_member(json, "private_rss_mib_end");
  CAPTURE(early);
  CAPTURE(end);
  CHECK(early > 0.0);
  CHECK(end - early <= kTwoPagesMiB);  // as the memory test allows
  // And the same as a run a tenth as long: nothing grows with the length.
  REQUIRE(run_cli(std::string("train ") + kRun + " --episodes 2000 --out short", dir).exit_code == 0);
  const double short_end = rss_member(dir + "/short/runs/nas-fp-seed1-run.json", "private_rss_mib_end");
  CAPTURE(short_end);
  CHECK(end - short_end <= kTwoPagesMiB);
  const std::string csv = slurp(dir + "/straight/runs/nas-fp-seed1.csv");
  CHECK(finite_rows(csv) == 20000u);

  // Killed (SIGINT, the real signal path) after episode 19,990, then resumed.
  const Outcome cut = run_cli("train " + kSoak + " --out cut", dir,
                              "NASDQN_TEST_SIGINT_AT_EPISODE=19990");
  CHECK(cut.exit_code == 1);
  const Outcome resumed = run_cli("train " + kSoak + " --out cut --resume", dir);
  REQUIRE(resumed.exit_code == 0);
  CHECK(without_last_column(slurp(dir + "/cut/runs/nas-fp-seed1.csv")) == without_last_column(csv));
  CHECK(slurp(dir + "/cut/runs/nas-fp-seed1-decisions.csv") ==
        slurp(dir + "/straight/runs/nas-fp-seed1-decisions.csv"));
  CHECK(slurp(dir + "/cut/policies/nas-fp-seed1.policy") == slurp(dir + "/straight/policies/nas-fp-seed1.policy"));
}
