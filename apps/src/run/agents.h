// The agents, by name: the paper's protocol's nas (NAS-DQN), random
// (Random-NAS), small/medium/large (fixed 2x32, 3x64, 4x128 ReLU); and
// nas-fp / random-fp, NAS-DQN and Random-NAS whose switches use the
// preserve+distill transfer (nasdqn/transfer.h) instead of the paper's
// overlap copy; grow, a network that grows along grow.ladder when its
// learning stalls (nasdqn/grow.h); race and random-race, race.challengers
// + 1 candidates trained side by side and compared at the same moment,
// nominated by the learned controller or uniformly (nasdqn/race.h). The
// other agents take transfer.mode from --set (grow always grows exactly;
// the race uses only the distillation settings, for race.restart=distill).
#pragma once

#include <string>
#include <vector>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

// Sets config->agent (and fixed_arch). false for an unknown name.
bool apply_agent(const std::string& name, nasdqn::TrainerConfig* config);

bool is_known_agent(const std::string& name);

// Relative cost of one run (weights touched per step, averaged over the
// search space for the NAS agents, times the candidates for the race):
// used to start the longest runs first.
double agent_cost(const nasdqn::TrainerConfig& config);

// "2x32-relu"
std::string arch_label(const nasdqn::ArchConfig& arch);

}  // namespace nasdqn_app
