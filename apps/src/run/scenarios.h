// Named initial-state distributions of the pendulum: the task a
// study runs its agents on. Each is a set of env.* values applied on top of
// the configuration; everything else (plant, horizon, rewards) stays as
// configured.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct Scenario {
  const char* name;
  const char* summary;  // one line for --help and the report
  float init_theta;     // theta0 ~ U(-x, x), rad
  float init_omega;     // omega0 ~ U(-x, x), rad/s
};

// balance: the paper's starts, within 0.1 rad and 0.1 rad/s of upright.
// recover: within 0.5 rad and 0.5 rad/s, beyond what tau_max = 2 can hold
//   against gravity from the edge, so the agent must let it swing and catch
//   it.
// swingup: theta0 over the whole circle (omega0 as in balance): most starts
//   hang low and need a swing-up.
const std::vector<Scenario>& scenarios();

// nullptr for an unknown name.
const Scenario* find_scenario(const std::string& name);

// "balance, recover, swingup"
std::string scenario_names();

// Sets config->plant.pendulum.init_theta and init_omega.
void apply_scenario(const Scenario& scenario, nasdqn::TrainerConfig* config);

}  // namespace nasdqn_app
