// Combining new agents' runs with the summaries kept beside them
// (combine.h), on hand-made configurations, metrics and runs: which
// parameters may differ, which summary runs are kept, the configuration
// the combined report states, and one report over both whose summary.json
// reads back as every agent. The command-line side (nasdqn study on a
// folder of summaries, the refusals, the rebuild from summaries alone) is
// in test_study_combine.cpp.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "report/combine.h"
#include "report/report_json.h"
#include "report/summary_parse.h"

using namespace nasdqn_app;

namespace {

// A committed study's configuration and the same with a new agent's.
ConfigMembers committed_config() {
  return {{"agents", "nas,small"}, {"seeds", "1,2"}, {"episodes", "2000"}, {"dqn.gamma", "0.99000001"}};
}

ConfigMembers grow_config() {
  return {{"agents", "grow"},       {"seeds", "1,2,3"},           {"episodes", "2000"},
          {"dqn.gamma", "0.99000001"}, {"grow.ladder", "2x32-relu,3x64-relu"}, {"deploy.smallest_within", "0"}};
}

RunMetrics run(const std::string& agent, unsigned seed, double final_mean) {
  RunMetrics m;
  m.agent = agent;
  m.seed = seed;
  m.episodes = 200;
  m.final_count = 100;
  m.final_mean = final_mean;
  m.greedy_mean = final_mean + 1.0;
  return m;
}

RunData run_files(const std::string& agent, unsigned seed, double level) {
  RunData r;
  r.agent = agent;
  r.seed = seed;
  r.has_episodes = true;
  r.returns.assign(200, level);
  r.arch.assign(200, "2x32-relu");
  return r;
}

SummaryRuns committed_summary() {
  SummaryRuns s;
  s.bootstrap.resamples = 300;
  s.config = committed_config();
  s.runs = {run("nas", 1, 150.0), run("nas", 2, 170.0), run("small", 1, 190.0), run("small", 2, 195.0)};
  return s;
}

}  // namespace

TEST_CASE("combine: only the new agents' parameters, agents and seeds may differ") {
  CHECK(is_new_agent_parameter("grow.ladder"));
  CHECK(is_new_agent_parameter("deploy.smallest_within"));
  CHECK(is_new_agent_parameter("race.challengers"));
  CHECK(is_new_agent_parameter("select.cost_weight"));
  CHECK_FALSE(is_new_agent_parameter("race.candidates"));  // the field table's names only
  CHECK_FALSE(is_new_agent_parameter("growth.rate"));
  CHECK_FALSE(is_new_agent_parameter("transfer.mode"));   // every agent that switches reads it
  CHECK_FALSE(is_new_agent_parameter("dqn.gamma"));
  CHECK_FALSE(is_new_agent_parameter("agents"));

  // Present in one and absent from the other, or different: allowed.
  CHECK(config_conflict(grow_config(), committed_config()) == "");
  ConfigMembers other_ladder = committed_config();
  other_ladder.emplace_back("grow.ladder", "2x32-relu");
  CHECK(config_conflict(grow_config(), other_ladder) == "");

  ConfigMembers gamma = grow_config();
  gamma[3].second = "0.899999976";
  CHECK(config_conflict(gamma, committed_config()) ==
        "dqn.gamma is 0.899999976 in config.json (the runs) and 0.99000001 in summary.json");
  CHECK(config_conflict(gamma, committed_config(), "this study") ==
        "dqn.gamma is 0.899999976 in this study and 0.99000001 in summary.json");
  ConfigMembers extra = grow_config();
  extra.emplace_back("controller.top_k", "5");
  CHECK(config_conflict(extra, committed_config()) ==
        "controller.top_k is 5 in config.json (the runs) and absent from summary.json");
  ConfigMembers missing = committed_config();
  missing.emplace_back("env.horizon", "200");
  CHECK(config_conflict(grow_config(), missing) ==
        "env.horizon is absent from config.json (the runs) and 200 in summary.json");
  CHECK(config_conflict(grow_config(), {}).find("summary.json records no configuration") == 0);
}

TEST_CASE("combine: a field a file lacks is the value its field says absence means, and only that") {
  // dqn.finite_check_every came after committed summaries; they ran with 1.
  ConfigMembers checked = committed_config();
  checked.emplace_back("dqn.finite_check_every", "1");
  CHECK(config_conflict(checked, committed_config()) == "");
  checked.back().second = "4";
  CHECK(config_conflict(checked, committed_config()) ==
        "dqn.finite_check_every is 4 in config.json (the runs) and absent from summary.json");
  // dqn.optimizer is written only away from the default: absent is sgd.
  ConfigMembers sgd = committed_config();
  sgd.emplace_back("dqn.optimizer", "sgd");
  CHECK(config_conflict(sgd, committed_config()) == "");
  ConfigMembers adam = committed_config();
  adam.emplace_back("dqn.optimizer", "adam");
  CHECK(config_conflict(adam, committed_config()) ==
        "dqn.optimizer is adam in config.json (the runs) and absent from summary.json");
}

TEST_CASE("combine: the summary's runs of agents neither run here nor named in config.json are kept") {
  SummaryRuns summary = committed_summary();
  summary.runs.push_back(run("grow", 1, 120.0));    // an earlier combine's grow
  summary.runs.push_back(run("medium", 1, 196.0));
  const std::vector<RunData> runs = {run_files("grow", 1, 180.0)};
  ConfigMembers config = grow_config();
  config[0].second = "grow,medium";  // medium named but not run yet: its old summary is not shown as current
  const std::vector<RunMetrics> kept = kept_summary_runs(summary, runs, config);
  REQUIRE(kept.size() == 4);
  for (const RunMetrics& m : kept) CHECK((m.agent == "nas" || m.agent == "small"));
}

TEST_CASE("combine: a study adds seeds to an agent the summary holds, and replaces only the seeds it runs") {
  SummaryRuns summary = committed_summary();
  summary.runs.push_back(run("grow", 1, 120.0));  // an earlier study's grow seeds 1 and 2
  summary.runs.push_back(run("grow", 2, 130.0));
  const std::vector<RunData> runs = {run_files("grow", 2, 180.0), run_files("grow", 3, 181.0)};
  ConfigMembers config = grow_config();
  config[1].second = "2,3";
  const std::vector<RunMetrics> kept = kept_summary_runs(summary, runs, config);
  REQUIRE(kept.size() == 5);
  std::size_t grows = 0;
  for (const RunMetrics& m : kept) {
    if (m.agent != "grow") continue;
    ++grows;
    CHECK(m.seed == 1);  // seed 2 is run again here: its new run counts
  }
  CHECK(grows == 1);
}

TEST_CASE("combine: the combined configuration lists every agent and seed and keeps both sides' new parameters") {
  ConfigMembers summary_config = committed_config();
  summary_config.emplace_back("race.challengers", "4");
  std::vector<RunMetrics> all = committed_summary().runs;
  all.push_back(run("grow", 3, 180.0));
  const ConfigMembers c = combined_config(grow_config(), summary_config, all);
  REQUIRE(c.size() == grow_config().size() + 1);
  CHECK(c[0] == std::make_pair(std::string("agents"), std::string("nas,small,grow")));  // report order
  CHECK(c[1] == std::make_pair(std::string("seeds"), std::string("1,2,3")));
  CHECK(c[4] == std::make_pair(std::string("grow.ladder"), std::string("2x32-relu,3x64-relu")));
  CHECK(c.back() == std::make_pair(std::string("race.challengers"), std::string("4")));
}

TEST_CASE("combine: the summary must be judged as the report judges") {
  SummaryRuns summary = committed_summary();
  ReportOptions options;
  options.bootstrap.resamples = 300;
  CHECK(judging_conflict(summary, options) == "");
  summary.metrics.threshold = 124.53;
  CHECK(judging_conflict(summary, options) ==
        "summary.json judged episodes to threshold at 124.5, this report at 150");
  summary.metrics.threshold = options.metrics.threshold;
  summary.metrics.final_window = 50;
  CHECK(judging_conflict(summary, options) == "summary.json judged the final window at 50, this report at 100");
  summary.metrics.final_window = options.metrics.final_window;
  summary.bootstrap.resamples = 10000;
  CHECK(judging_conflict(summary, options) ==
        "summary.json judged bootstrap resamples at 10000, this report at 300");
}

TEST_CASE("combine: one report over runs and kept summaries, whose summary.json holds every agent") {
  ReportOptions options;
  options.bootstrap.resamples = 300;
  std::vector<RunData> runs = {run_files("grow", 2, 185.0), run_files("grow", 1, 175.0)};
  std::vector<RunMetrics> kept = committed_summary().runs;
  const std::string note = kept_runs_note(kept);
  CHECK(note.rfind("4 runs of nas, small from summary.json", 0) == 0);
  const ReportContents r = assemble_report(std::move(runs), kept, grow_config(), options);
  // Every run in agent order, then seed; the run files' runs only in `runs`.
  REQUIRE(r.run_metrics.size() == 6);
  const char* const order[][2] = {{"nas", "1"},   {"nas", "2"},  {"small", "1"},
                                  {"small", "2"}, {"grow", "1"}, {"grow", "2"}};
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(r.run_metrics[k].agent == order[k][0]);
    CHECK(std::to_string(r.run_metrics[k].seed) == order[k][1]);
  }
  CHECK(r.runs.size() == 2);
  REQUIRE(r.agents.size() == 3);
  CHECK(r.agents[2].agent == "grow");
  CHECK(r.agents[2].final_mean.mean == doctest::Approx(180.0));
  CHECK(r.agents[0].final_mean.mean == doctest::Approx(160.0));  // nas from the summary: 150 and 170

  SummaryRuns back;
  std::string error;
  REQUIRE_MESSAGE(parse_summary_runs(summary_json(r), &back, &error), error);
  REQUIRE(back.runs.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(back.runs[k].agent == r.run_metrics[k].agent);
    CHECK(back.runs[k].final_mean == r.run_metrics[k].final_mean);
  }
  CHECK(back.runs[4].files.episodes);         // a run read from its files says so
  CHECK_FALSE(back.runs[0].files.episodes);   // a kept one keeps what its summary said (nothing here)
}
