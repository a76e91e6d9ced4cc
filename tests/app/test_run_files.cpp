// The run files' names, architecture names and the report's agent order.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "report/report_agents.h"
#include "report/report_figures.h"
#include "report/run_reader.h"
#include "common/run_files.h"

using namespace nasdqn_app;

TEST_CASE("run files: names, torn lines and architecture names") {
  std::string agent;
  unsigned seed = 0;
  RunFileKind kind = RunFileKind::kEpisodes;
  REQUIRE(parse_run_file_name("nas-seed12.csv", &agent, &seed, &kind));
  CHECK(agent == "nas");
  CHECK(seed == 12);
  CHECK(kind == RunFileKind::kEpisodes);
  REQUIRE(parse_run_file_name("my-agent-seed3-decisions.csv", &agent, &seed, &kind));
  CHECK(agent == "my-agent");
  CHECK(seed == 3);
  CHECK(kind == RunFileKind::kDecisions);
  REQUIRE(parse_run_file_name("large-seed1-run.json", &agent, &seed, &kind));
  CHECK(kind == RunFileKind::kRunJson);
  CHECK_FALSE(parse_run_file_name("summary.csv", &agent, &seed, &kind));
  CHECK_FALSE(parse_run_file_name("nas-seed.csv", &agent, &seed, &kind));
  CHECK_FALSE(parse_run_file_name("nas-seed01.csv", &agent, &seed, &kind));
  CHECK(run_arch_name("4", "128", "leaky_relu") == "4x128-lrelu");

  const std::vector<std::string> names = paper_arch_names();
  REQUIRE(names.size() == 27);
  CHECK(names[0] == "2x32-relu");
  CHECK(names[1] == "2x32-tanh");
  CHECK(names[2] == "2x32-lrelu");
  CHECK(names[3] == "2x64-relu");
  CHECK(names[26] == "4x128-lrelu");

  CHECK(ordered_agents({"zeta", "large", "alpha", "nas", "small", "random", "medium", "nas"}) ==
        std::vector<std::string>{"nas", "random", "small", "medium", "large", "alpha", "zeta"});
  CHECK(ordered_agents({"random-fp", "large", "nas-fp", "random", "nas", "alpha"}) ==
        std::vector<std::string>{"nas", "nas-fp", "random", "random-fp", "large", "alpha"});
}
