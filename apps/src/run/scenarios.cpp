#include "run/scenarios.h"

namespace nasdqn_app {

const std::vector<Scenario>& scenarios() {
  // The float nearest pi, so that U(-x, x) covers the circle (-pi, pi].
  static const std::vector<Scenario> kAll = {
      {"balance", "starts within 0.1 rad and 0.1 rad/s of upright (the paper's)", 0.1f, 0.1f},
      {"recover", "starts within 0.5 rad and 0.5 rad/s: let it swing, then catch it", 0.5f, 0.5f},
      {"swingup", "theta0 anywhere on the circle, omega0 within 0.1 rad/s", 3.14159274f, 0.1f},
  };
  return kAll;
}

const Scenario* find_scenario(const std::string& name) {
  for (const Scenario& s : scenarios()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

std::string scenario_names() {
  std::string names;
  for (const Scenario& s : scenarios()) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

void apply_scenario(const Scenario& scenario, nasdqn::TrainerConfig* config) {
  config->plant.pendulum.init_theta = scenario.init_theta;
  config->plant.pendulum.init_omega = scenario.init_omega;
}

}  // namespace nasdqn_app
