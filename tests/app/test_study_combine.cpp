// New agents' runs joining a scenario kept as config.json + summary.json
// (combine.h, kept_summaries.h), through the binary on tiny studies: the
// combined report holds every agent, its summary.json rebuilds the study
// alone byte for byte, a rebuild over it changes nothing, and every
// configuration that is not one experiment is refused in one line with
// nothing written.
#include <filesystem>
#include <string>

#include "crash_harness.h"
#include "report/summary_parse.h"
#include "text_files.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

const char* const kTiny =
    "--scenarios balance --seeds 2 --episodes 6 --interval 2 --set env.horizon=30 --set dqn.learning_starts=40 "
    "--set dqn.batch_size=8 --set dqn.replay_capacity=200 --checkpoint-every 2 --jobs 1";

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

Outcome study(const std::string& agents, const std::string& out, const std::string& dir, const std::string& more = "") {
  return run_cli("study " + std::string(kTiny) + " --agents " + agents + " --out " + out + more, dir, frozen_env());
}

// A finished study of nas and small, made once per process (each study
// solves its pendulum's DP once) and copied by the test cases.
const std::string& made_study() {
  static const std::string made = [] {
    const std::string dir = scratch_dir("study_combine_made");
    REQUIRE(study("nas,small", "made", dir).exit_code == 0);
    return dir + "/made";
  }();
  return made;
}

// A scenario as the committed reference keeps it: config.json and
// summary.json, no runs; copied from the study of nas and small.
void keep_as_summaries(const std::string& dir, const std::string& to) {
  fs::create_directories(dir + "/" + to + "/balance");
  for (const char* file : {"config.json", "summary.json"}) {
    fs::copy_file(made_study() + "/balance/" + file, dir + "/" + to + "/balance/" + file);
  }
}

nasdqn_app::SummaryRuns read_summary(const std::string& path) {
  nasdqn_app::SummaryRuns s;
  std::string error;
  CHECK_MESSAGE(nasdqn_app::parse_summary_runs(slurp(path), &s, &error), error);
  return s;
}

std::string config_value(const nasdqn_app::SummaryRuns& s, const std::string& key) {
  for (const auto& member : s.config) {
    if (member.first == key) return member.second;
  }
  return "(absent)";
}

}  // namespace

TEST_CASE("study: new agents join a scenario kept as summaries; its summary.json then rebuilds the study alone") {
  const std::string dir = scratch_dir("study_combine");
  keep_as_summaries(dir, "ref");
  const Outcome joined = study("medium", "ref", dir);
  CAPTURE(joined.err);
  REQUIRE(joined.exit_code == 0);

  // One scenario with all three agents, two runs each.
  const std::string csv = slurp(dir + "/ref/study.csv");
  CHECK(count_lines(csv) == 1 + 3);
  for (const char* row : {"\nbalance,nas,2,", "\nbalance,small,2,", "\nbalance,medium,2,"}) {
    CAPTURE(row);
    CHECK(contains(csv, row));
  }
  // config.json is the new runs'; summary.json holds every agent and the
  // combined configuration; the report says which runs came from where.
  CHECK(contains(slurp(dir + "/ref/balance/config.json"), "\"agents\": \"medium\","));
  const nasdqn_app::SummaryRuns combined = read_summary(dir + "/ref/balance/summary.json");
  REQUIRE(combined.runs.size() == 6);
  CHECK(combined.runs[0].agent == "nas");
  CHECK(combined.runs[2].agent == "small");
  CHECK(combined.runs[4].agent == "medium");
  CHECK(config_value(combined, "agents") == "nas,small,medium");
  CHECK(contains(slurp(dir + "/ref/balance/summary.md"), "4 runs of nas, small from summary.json"));
  CHECK_FALSE(fs::exists(dir + "/ref/balance/runs/nas-seed1.csv"));
  // The fixed networks' cost per action, derived or read, in the study.
  const std::string md = slurp(dir + "/ref/study.md");
  CHECK(contains(md, "| Fixed small (2x32) | 2 of 2 | 1216 | 11993 | 2x32-relu (2) |"));
  CHECK(contains(md, "| Fixed medium (3x64) | 2 of 2 | 8576 | 69762 | 3x64-relu (2) |"));
  CHECK(fs::exists(dir + "/ref/figures/cost_plane_balance.svg"));

  // The combined summary alone, without runs/, rebuilds the same study.
  fs::create_directories(dir + "/alone/balance");
  for (const char* file : {"config.json", "summary.json", "report.html"}) {
    fs::copy_file(dir + "/ref/balance/" + file, dir + "/alone/balance/" + file);
  }
  const Outcome alone = run_cli("report --study alone", dir);
  CAPTURE(alone.err);
  REQUIRE(alone.exit_code == 0);
  for (const char* file : {"study.md", "study.csv", "study.html", "figures/performance_profile_balance.svg",
                           "figures/cost_plane_balance.svg"}) {
    CAPTURE(file);
    CHECK(slurp(dir + "/alone/" + file) == slurp(dir + "/ref/" + file));
  }

  // The runs win over the summary's own copy of them: a rebuild over the
  // combined summary.json writes it again unchanged.
  const std::string before = slurp(dir + "/ref/balance/summary.json");
  REQUIRE(run_cli("report ref/balance", dir).exit_code == 0);
  CHECK(slurp(dir + "/ref/balance/summary.json") == before);

  // The same with --resume on a fresh copy: the same study.
  keep_as_summaries(dir, "resumed");
  REQUIRE(study("medium", "resumed", dir, " --resume").exit_code == 0);
  CHECK(slurp(dir + "/resumed/study.csv") == csv);
}

TEST_CASE("study: runs and summaries that are not one experiment are refused in one line, nothing written") {
  const std::string dir = scratch_dir("study_combine_refused");

  // Another discount: named with both values, before any file is written.
  keep_as_summaries(dir, "other");
  const std::string config = slurp(dir + "/other/balance/config.json");
  const Outcome gamma = study("medium", "other", dir, " --set dqn.gamma=0.9");
  CHECK(gamma.exit_code == 2);
  CHECK(count_lines(gamma.err) == 1);
  CHECK(contains(gamma.err, "dqn.gamma is 0.899999976 in this study and 0.99000001 in summary.json"));
  CHECK_FALSE(fs::exists(dir + "/other/balance/runs"));
  CHECK(slurp(dir + "/other/balance/config.json") == config);

  // A parameter only the new agents read may be in one and not the other.
  keep_as_summaries(dir, "grown");
  std::string summary = slurp(dir + "/grown/balance/summary.json");
  const std::size_t at = summary.find("\"config\": {");
  REQUIRE(at != std::string::npos);
  summary.insert(at + 11, "\"grow.interval\": \"50\", ");
  write_text(dir + "/grown/balance/summary.json", summary);
  const Outcome grown = study("medium", "grown", dir);
  CAPTURE(grown.err);
  REQUIRE(grown.exit_code == 0);
  CHECK(config_value(read_summary(dir + "/grown/balance/summary.json"), "grow.interval") == "50");

  // Runs beside a summary of another experiment: the run report and the
  // study report refuse, naming the key and both values, and write nothing.
  std::string edited = slurp(dir + "/grown/balance/summary.json");
  const std::size_t gamma_at = edited.find("\"dqn.gamma\": \"0.99000001\"");
  REQUIRE(gamma_at != std::string::npos);
  edited.replace(gamma_at, 25, "\"dqn.gamma\": \"0.5\"");
  write_text(dir + "/grown/balance/summary.json", edited);
  const std::string study_md = slurp(dir + "/grown/study.md");
  for (const char* args : {"report grown/balance", "report --study grown"}) {
    CAPTURE(args);
    const Outcome refused = run_cli(args, dir);
    CHECK(refused.exit_code == 2);
    CHECK(count_lines(refused.err) == 1);
    CHECK(contains(refused.err, "grown/balance: dqn.gamma is 0.99000001 in config.json (the runs) and 0.5 in "
                                "summary.json; only agents, seeds and grow.*, deploy.*, race.*, select.* may differ"));
  }
  CHECK(slurp(dir + "/grown/balance/summary.json") == edited);
  CHECK(slurp(dir + "/grown/study.md") == study_md);

  // A folder that already has runs keeps today's rule: its config.json is
  // those runs', and another study's parameters are refused.
  const Outcome extended = study("large", "grown", dir);
  CHECK(extended.exit_code == 2);
  CHECK(contains(extended.err, "holds other parameters than this study's"));
}

TEST_CASE("report: a run directory's own earlier summary.json never stops its report") {
  const std::string dir = scratch_dir("study_combine_own");
  fs::copy(made_study(), dir + "/made", fs::copy_options::recursive);
  // Of another format, naming only agents whose runs are here: not read.
  write_text(dir + "/made/balance/summary.json", "{\"runs\": [{\"agent\": \"nas\"}, {\"agent\": \"small\"}]}\n");
  CHECK(run_cli("report made/balance", dir).exit_code == 0);
  CHECK(contains(slurp(dir + "/made/balance/summary.json"), "\"parameters\""));
  // One that names other agents but is no summary: refused, not overwritten
  // (it may be the only copy of runs made elsewhere).
  const std::string foreign = "{\"runs\": [{\"agent\": \"large\"}]}\n";
  write_text(dir + "/made/balance/summary.json", foreign);
  const Outcome refused = run_cli("report made/balance", dir);
  CHECK(refused.exit_code == 2);
  CHECK(contains(refused.err, "summary.json: no \"parameters\" object; move it away to report"));
  CHECK(slurp(dir + "/made/balance/summary.json") == foreign);
}
