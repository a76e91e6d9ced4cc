// How agents appear in the report: their order (the paper's five first, in
// the paper's order, then any other name alphabetically), a readable label
// and a fixed colour, so the same agent looks the same in every figure and
// every report.
#pragma once

#include <string>
#include <vector>

namespace nasdqn_app {

// Strict weak order for agent names as described above.
bool agent_before(const std::string& a, const std::string& b);

// The distinct names of `names`, sorted by agent_before.
std::vector<std::string> ordered_agents(const std::vector<std::string>& names);

// "NAS-DQN", "Random-NAS", "Fixed small (2x32)", ...; other agents by name.
std::string agent_label(const std::string& agent);

// The paper's agents have their own colours (Okabe-Ito, distinguishable
// with the common colour-vision deficiencies); any other agent takes the
// next colour of a second palette by its position among the other agents.
std::string agent_colour(const std::string& agent, const std::vector<std::string>& all_agents);

}  // namespace nasdqn_app
