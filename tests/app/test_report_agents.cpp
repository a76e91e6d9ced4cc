// How the agents that pick a network for deployment (grow, race,
// random-race) appear in the reports: labels, their place after the fixed
// networks, colours no other agent has, and their timelines.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "report/report_agents.h"

using namespace nasdqn_app;

TEST_CASE("report agents: grow, race and random-race after the fixed networks, each in its own colour") {
  CHECK(agent_label("grow") == "Grow on plateau");
  CHECK(agent_label("race") == "Race at the same moment");
  CHECK(agent_label("random-race") == "Random race");
  const std::vector<std::string> all = {"random-race", "zeta", "grow", "large", "race", "nas", "small",
                                        "medium",      "nas-fp", "random", "random-fp", "alpha"};
  CHECK(ordered_agents(all) == std::vector<std::string>{"nas", "nas-fp", "random", "random-fp", "small", "medium",
                                                        "large", "grow", "race", "random-race", "alpha", "zeta"});
  // Distinct across all twelve, the two unknown agents included.
  std::vector<std::string> colours;
  for (const std::string& a : all) colours.push_back(agent_colour(a, all));
  for (std::size_t i = 0; i < colours.size(); ++i) {
    for (std::size_t j = i + 1; j < colours.size(); ++j) {
      CAPTURE(all[i]);
      CAPTURE(all[j]);
      CHECK(colours[i] != colours[j]);
    }
  }
  CHECK(agent_colour("grow", all) == "#999933");
  for (const char* agent : {"grow", "race", "random-race"}) {
    CAPTURE(agent);
    CHECK(agent_changes_architecture(agent));
  }
  CHECK_FALSE(agent_changes_architecture("large"));
}
