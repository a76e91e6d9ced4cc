// The agents by name, from the library's table of presets
// (nasdqn/agents.h): nas, random, small, medium, large, nas-fp, random-fp,
// grow, race and random-race. The agents that do not set transfer.mode take
// it from --set (grow always grows exactly; the race uses only the
// distillation settings, for race.restart=distill).
#pragma once

#include <string>
#include <vector>

#include "nasdqn/agents.h"
#include "nasdqn/trainer.h"

namespace nasdqn_app {

// Sets config->agent (and fixed_arch). false for an unknown name.
bool apply_agent(const std::string& name, nasdqn::TrainerConfig* config);

bool is_known_agent(const std::string& name);

// "nas, random, small, ...": every agent's name, in the table's order.
std::string known_agent_names();

// Relative cost of one run (weights touched per step, averaged over the
// search space for the NAS agents, times the candidates for the race):
// used to start the longest runs first.
double agent_cost(const nasdqn::TrainerConfig& config);

// "2x32-relu"
std::string arch_label(const nasdqn::ArchConfig& arch);

}  // namespace nasdqn_app
