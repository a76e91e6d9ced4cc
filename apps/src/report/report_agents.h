// How agents appear in the report: their order (the paper's five first, in
// the paper's order, with the preserve+distill variants nas-fp and
// random-fp right after nas and random, then grow, race and random-race,
// then any other name alphabetically), a readable label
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

// "NAS-DQN", "NAS-DQN (preserve+distill)", "Random-NAS", "Fixed small
// (2x32)", ...; other agents by name.
std::string agent_label(const std::string& agent);

// nas, nas-fp, random, random-fp, grow, race and random-race: the agents
// that write architecture updates worth showing (timelines, a warning when the decisions are
// missing).
bool agent_changes_architecture(const std::string& agent);

// The paper's agents have their own colours (Okabe-Ito, distinguishable
// with the common colour-vision deficiencies), nas-fp, random-fp, grow,
// race and random-race fixed ones of second palettes; any other agent takes
// the next of the remaining colours by its position among the other agents.
std::string agent_colour(const std::string& agent, const std::vector<std::string>& all_agents);

}  // namespace nasdqn_app
