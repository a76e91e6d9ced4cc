// The agents of the paper's protocol, by name: nas (NAS-DQN), random
// (Random-NAS), small/medium/large (fixed 2x32, 3x64, 4x128 ReLU).
#pragma once

#include <string>
#include <vector>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

// Sets config->agent (and fixed_arch). false for an unknown name.
bool apply_agent(const std::string& name, nasdqn::TrainerConfig* config);

bool is_known_agent(const std::string& name);

// Relative cost of one run (weights touched per step, averaged over the
// search space for the NAS agents): used to start the longest runs first.
double agent_cost(const nasdqn::TrainerConfig& config);

// "2x32-relu"
std::string arch_label(const nasdqn::ArchConfig& arch);

}  // namespace nasdqn_app
