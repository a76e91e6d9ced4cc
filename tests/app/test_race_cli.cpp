// The race agents through the host program: bad race and select values
// refused with one line and nothing written; a run's decisions.csv carries
// every candidate of each evaluation, run.json the incumbent it deployed;
// other agents leave the race columns empty; footprint --agent race prints
// the candidates; an interrupted race resumes to the uninterrupted files.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "json_text.h"
#include "common/run_files.h"

using namespace nasdqn_app_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string cell;
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

// 8 episodes of 30 steps, an evaluation every 2 episodes on 3 start states,
// two challengers, short distillations.
const char* const kTinyRace =
    "--episodes 8 --set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=8 "
    "--set dqn.replay_capacity=300 --set race.interval=2 --set race.eval_episodes=3 --set race.challengers=2 "
    "--set transfer.distill_max_steps=20";


// The decisions CSV as rows of named cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string at(std::size_t row, const std::string& column) const {
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == column) return rows[row][k];
    }
    FAIL("no column " << column);
    return "";
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  CHECK(line == nasdqn_app::kDecisionCsvHeader);
  csv.header = split(line, ',');
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line, ','));
    CHECK(csv.rows.back().size() == csv.header.size());
  }
  return csv;
}

}  // namespace

TEST_CASE("bad race and select values: one line, exit code 2, nothing written") {
  const std::string dir = scratch_dir("race_bad_input");
  const char* const cases[] = {
      "train --agent race --seed 1 --set race.challengers=5 --out out",       // over kMaxChallengers
      "train --agent race --seed 1 --set select.cost_weight=-1 --out out",
      "train --agent race --seed 1 --set select.cost_weight=nan --out out",
      "train --agent race --seed 1 --set select.cost_weight=inf --out out",
      "train --agent race --seed 1 --set race.eval_episodes=0 --out out",
      "train --agent race --seed 1 --set race.eval_episodes=257 --out out",
      "train --agent race --seed 1 --set race.interval=0 --out out",
      "train --agent race --seed 1 --set race.restart=warm --out out",
      "train --agent race --seed 1 --set race.nomination=best --out out",
      // Four candidates over a two-configuration space.
      ("train --agent random-race --seed 1 --set space.layers=2 --set space.units=32 "
       "--set space.activations=relu,tanh --out out"),
      "run --agents race --seeds 1 --set select.cost_weight=-0.5 --out out",
  };
  for (const char* args : cases) {
    CAPTURE(args);
    const Outcome o = run_cli(args, dir);
    CHECK(o.exit_code == 2);
    CHECK(line_count(o.err) == 1);
    CHECK(o.err.rfind("nasdqn", 0) == 0);
    CHECK_FALSE(fs::exists(dir + "/out"));
  }
  const Outcome k = run_cli("train --agent race --seed 1 --set race.challengers=5 --out out", dir);
  CHECK(k.err.find("race.challengers") != std::string::npos);
  const Outcome w = run_cli("train --agent race --seed 1 --set select.cost_weight=nan --out out", dir);
  CHECK(w.err.find("select.cost_weight") != std::string::npos);
}

TEST_CASE("a race run records every candidate of each evaluation and deploys the winner of the last") {
  const std::string dir = scratch_dir("race_run");
  int promotions_unweighted = 0;
  Csv csv;
  for (const double w : {0.0, 0.5}) {
    CAPTURE(w);
    const std::string out = w == 0.0 ? "out" : "weighted";
    const Outcome o = run_cli(std::string("train --agent race --seed 2 ") + kTinyRace +
                                  " --set select.cost_weight=" + (w == 0.0 ? "0" : "0.5") + " --out " + out,
                              dir);
    INFO(o.err);
    REQUIRE(o.exit_code == 0);
    const std::string stem = "race-seed2";
    csv = read_csv(nasdqn_app::decisions_csv_path(dir + "/" + out, stem));
    REQUIRE(csv.rows.size() == 4u);  // episodes 2, 4, 6, 8
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      CAPTURE(r);
      CHECK(csv.at(r, "race_check") == "1");
      CHECK(csv.at(r, "grow_check") == "0");
      const std::vector<std::string> names = split(csv.at(r, "candidates"), ';');
      const std::vector<std::string> evals = split(csv.at(r, "candidate_evals"), ';');
      const std::vector<std::string> macs = split(csv.at(r, "candidate_macs"), ';');
      const std::vector<std::string> scores = split(csv.at(r, "candidate_scores"), ';');
      REQUIRE(names.size() == 3u);
      REQUIRE(evals.size() == 3u);
      REQUIRE(macs.size() == 3u);
      REQUIRE(scores.size() == 3u);
      CHECK(split(csv.at(r, "candidate_stds"), ';').size() == 3u);
      // The chosen incumbent is a candidate with the best score.
      double best = -1e30;
      for (std::size_t k = 0; k < 3; ++k) {
        const double score = std::stod(scores[k]);
        const double expected = std::stod(evals[k]) - w * std::stod(macs[k]) / 1000.0;
        CHECK(score == doctest::Approx(expected).epsilon(1e-5));
        best = score > best ? score : best;
      }
      bool chosen_is_best = false;
      for (std::size_t k = 0; k < 3; ++k) chosen_is_best |= names[k] == csv.at(r, "chosen") && std::stod(scores[k]) == best;
      CHECK(chosen_is_best);
      CHECK(csv.at(r, "promoted") == (csv.at(r, "previous") != csv.at(r, "chosen") ? "1" : "0"));
      CHECK(csv.at(r, "switched") == csv.at(r, "promoted"));
      if (w == 0.0) promotions_unweighted += csv.at(r, "promoted") == "1" ? 1 : 0;
    }
    const std::string run_json = nasdqn_app::run_json_path(dir + "/" + out, stem);
    CHECK(json_text(run_json, "deployed_arch") == csv.at(3, "chosen"));
    CHECK(json_text(run_json, "interval") == "2");
  }
  CHECK(promotions_unweighted >= 1);

  // random-race runs the same way; a nas run leaves the race columns empty.
  const Outcome u = run_cli(std::string("train --agent random-race --seed 2 ") + kTinyRace + " --out uniform", dir);
  INFO(u.err);
  REQUIRE(u.exit_code == 0);
  const Csv uniform = read_csv(nasdqn_app::decisions_csv_path(dir + "/uniform", "random-race-seed2"));
  REQUIRE(uniform.rows.size() == 4u);
  CHECK(uniform.at(0, "race_check") == "1");
  CHECK(uniform.at(0, "score_updated") == "0");
  CHECK(csv.at(0, "score_updated") == "1");
  REQUIRE(run_cli("train --agent nas --seed 1 --episodes 4 --interval 2 --set env.horizon=30 "
                  "--set dqn.learning_starts=40 --set dqn.batch_size=8 --set dqn.replay_capacity=300 --out nas",
                  dir)
              .exit_code == 0);
  const Csv nas = read_csv(nasdqn_app::decisions_csv_path(dir + "/nas", "nas-seed1"));
  REQUIRE_FALSE(nas.rows.empty());
  CHECK(nas.at(0, "race_check") == "0");
  CHECK(nas.at(0, "candidates").empty());
  CHECK(nas.at(0, "candidate_scores").empty());
  CHECK(nas.at(0, "promoted") == "0");
}

TEST_CASE("footprint --agent race prints the candidates, sized by race.challengers") {
  const Outcome race = run_cli("footprint --agent race --set race.challengers=1");
  REQUIRE(race.exit_code == 0);
  CHECK(race.out.find("race candidates") != std::string::npos);
  const Outcome nas = run_cli("footprint --agent nas");
  REQUIRE(nas.exit_code == 0);
  CHECK(nas.out.find("race candidates") == std::string::npos);
  auto race_bytes = [](const std::string& out) {
    const std::size_t at = out.find("race candidates");
    return std::stoull(out.substr(out.find('|', at) + 1));
  };
  const Outcome more = run_cli("footprint --agent race --set race.challengers=3");
  REQUIRE(more.exit_code == 0);
  // Two more candidates: two more (online + target) pairs of 4x128 (50,435 floats each network).
  CHECK(race_bytes(more.out) - race_bytes(race.out) == 2u * 2u * ((50435u * 4u + 63u) / 64u * 64u));
}

TEST_CASE("a race interrupted mid-run resumes to the files of an uninterrupted run") {
  const std::string dir = scratch_dir("race_resume");
  const std::string tiny = "--episodes 10 --set env.horizon=30 --set dqn.learning_starts=40 --set dqn.batch_size=8 "
                           "--set dqn.replay_capacity=300 --set race.interval=3 --set race.eval_episodes=3 "
                           "--set race.challengers=2 --set transfer.distill_max_steps=20 --set space.layers=1,2 "
                           "--set space.units=8,16 --checkpoint-every 2";
  const std::string args = "run --agents race,random-race --seeds 1 " + tiny + " --jobs 2 --out ";
  REQUIRE(run_cli(args + "straight", dir).exit_code == 0);
  const Outcome cut = run_cli(args + "cut", dir, "NASDQN_TEST_SIGINT_AT_EPISODE=5");
  CHECK(cut.exit_code == 1);
  const Outcome resumed = run_cli("run --resume --out cut", dir);
  INFO(resumed.err);
  CHECK(resumed.exit_code == 0);
  for (const char* stem : {"race-seed1", "random-race-seed1"}) {
    CAPTURE(stem);
    const std::string a = slurp(dir + "/straight/runs/" + stem + ".csv");
    CHECK(line_count(a) == 11);
    CHECK(without_last_column(a) == without_last_column(slurp(dir + "/cut/runs/" + stem + ".csv")));
    CHECK(slurp(dir + "/straight/runs/" + stem + "-decisions.csv") ==
          slurp(dir + "/cut/runs/" + stem + "-decisions.csv"));
    CHECK(slurp(dir + "/straight/policies/" + stem + ".policy") == slurp(dir + "/cut/policies/" + stem + ".policy"));
  }
}
