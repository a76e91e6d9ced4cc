// Named tasks a study runs its agents on: a set of `--set` assignments
// applied on top of the configuration (the user's own --set come after
// them). The pendulum's scenarios are its initial-state distributions;
// cartpole is CartPole-v1 with the learner settings it needs.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct Scenario {
  std::string name;
  std::string summary;                // one line for --help and the report
  std::vector<std::string> settings;  // "name=value", in order
};

// balance: the paper's starts, within 0.1 rad and 0.1 rad/s of upright.
// recover: within 0.5 rad and 0.5 rad/s, beyond what tau_max = 2 can hold
//   against gravity from the edge, so the agent must let it swing and catch
//   it.
// swingup: theta0 over the whole circle (omega0 as in balance): most starts
//   hang low and need a swing-up.
// cartpole: CartPole-v1 (nasdqn/cartpole.h) with plain SGD at a learning
//   rate of 0.01, the Huber band and the gradient clip at 10 (its returns
//   reach 500, where the pendulum's defaults of 1 would take most of a run
//   to move Q that far) and bootstrapping through the 500-step time limit
//   (Gymnasium's convention); apps/reference-run/README.md has how these
//   were chosen and what they measure.
const std::vector<Scenario>& scenarios();

// nullptr for an unknown name.
const Scenario* find_scenario(const std::string& name);

// "balance, recover, swingup, cartpole"
std::string scenario_names();

// Applies the scenario's settings to *config; false (and *error) if one is
// refused, which a scenario of this table never is.
bool apply_scenario(const Scenario& scenario, nasdqn::TrainerConfig* config, std::string* error);

}  // namespace nasdqn_app
