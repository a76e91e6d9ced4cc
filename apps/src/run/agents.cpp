#include "run/agents.h"

namespace nasdqn_app {

bool apply_agent(const std::string& name, nasdqn::TrainerConfig* c) {
  const nasdqn::AgentPreset* preset = nasdqn::agent_preset_find(name.c_str());
  if (preset == nullptr) return false;
  nasdqn::agent_preset_apply(*preset, nasdqn::FixedShapes{}, *c);
  return true;
}

bool is_known_agent(const std::string& name) { return nasdqn::agent_preset_find(name.c_str()) != nullptr; }

std::string known_agent_names() {
  std::size_t count = 0;
  const nasdqn::AgentPreset* presets = nasdqn::agent_presets(&count);
  std::string out;
  for (std::size_t k = 0; k < count; ++k) out += (k ? ", " : "") + std::string(presets[k].name);
  return out;
}

double agent_cost(const nasdqn::TrainerConfig& c) {
  double per_step = 0;
  if (c.agent == nasdqn::AgentKind::kFixed) {
    per_step = static_cast<double>(nasdqn::param_count(c.fixed_arch));
  } else if (c.agent == nasdqn::AgentKind::kGrow) {
    // It may climb to the top: rank it as its largest rung.
    for (std::uint16_t k = 0; k < c.grow.ladder.size; ++k) {
      const double n = static_cast<double>(nasdqn::param_count(c.grow.ladder.rungs[k]));
      per_step = n > per_step ? n : per_step;
    }
  } else {
    for (std::uint16_t k = 0; k < c.space.size; ++k) per_step += static_cast<double>(nasdqn::param_count(c.space.configs[k]));
    per_step /= c.space.size > 0 ? c.space.size : 1;
    // The race trains all its candidates every step.
    if (c.agent == nasdqn::AgentKind::kRace) per_step *= static_cast<double>(c.race.challengers + 1u);
  }
  // A fixed per-step cost (environment, replay gather, action selection)
  // keeps tiny networks from being ranked as free.
  return (per_step + 2000.0) * static_cast<double>(c.total_episodes) * static_cast<double>(c.plant.pendulum.horizon);
}

std::string arch_label(const nasdqn::ArchConfig& arch) {
  char buf[32];
  nasdqn::arch_name(arch, buf, sizeof buf);
  return buf;
}

}  // namespace nasdqn_app
