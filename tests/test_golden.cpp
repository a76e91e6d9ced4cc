// The golden test: the fixed scenario must reproduce the stored results to
// the bit, on every compiler, optimisation level and CPU.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/golden_text.h"

using namespace nasdqn_test;

namespace {
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits into lines so a mismatch reports the agent that moved.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}
// The text against tests/golden/<file>, line by line.
void check_against(const std::string& file, const std::string& text) {
  const std::string expected = read_file(std::string(NASDQN_GOLDEN_DIR) + "/" + file);
  REQUIRE_MESSAGE(!expected.empty(), "missing tests/golden/" << file << " (run tools/regen-golden)");
  const std::vector<std::string> want = lines_of(expected);
  const std::vector<std::string> got = lines_of(text);
  REQUIRE(want.size() == got.size());
  for (std::size_t k = 0; k < want.size(); ++k) CHECK(got[k] == want[k]);
}
}  // namespace

TEST_CASE("golden scenario reproduces tests/golden/golden_scenario.txt bit for bit") {
  static GoldenRun run;
  REQUIRE(run_golden(&run));
  check_against("golden_scenario.txt", golden_text(run));
  MESSAGE("golden: " << hex64(run.combined));
}

TEST_CASE("the scenario on CartPole-v1 reproduces tests/golden/cartpole_golden.txt bit for bit") {
  static GoldenRun run;
  REQUIRE(run_golden(&run, nasdqn::PlantKind::kCartPole));
  check_against("cartpole_golden.txt", cartpole_golden_text(run));
  CHECK(run.agents[0].switches >= 1u);  // nas switches on this plant too
  for (const auto& agent : run.agents) CHECK(agent.decisions == 3u);
  MESSAGE("cartpole golden: " << hex64(run.combined));
}

TEST_CASE("the scenario exercises what it must: switches for the NAS agents, none for fixed") {
  static GoldenRun run;
  REQUIRE(run_golden(&run));
  CHECK(run.agents[0].switches >= 2u);
  CHECK(run.agents[1].switches >= 2u);
  for (int a = 2; a < 5; ++a) CHECK(run.agents[a].switches == 0u);
  CHECK(run.agents[5].switches >= 1u);  // nas-fp: transfer and distillation run
  for (const auto& agent : run.agents) CHECK(agent.decisions == 3u);
}
