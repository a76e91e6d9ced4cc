#include "run/agents.h"

namespace nasdqn_app {

bool apply_agent(const std::string& name, nasdqn::TrainerConfig* c) {
  if (name == "nas") {
    c->agent = nasdqn::AgentKind::kNasDqn;
  } else if (name == "random") {
    c->agent = nasdqn::AgentKind::kRandomNas;
  } else if (name == "nas-fp" || name == "random-fp") {
    // The same agents with switches that keep what was learned.
    c->agent = name == "nas-fp" ? nasdqn::AgentKind::kNasDqn : nasdqn::AgentKind::kRandomNas;
    c->transfer.mode = nasdqn::TransferMode::kPreserveDistill;
  } else if (name == "grow") {
    // Grows along grow.ladder when learning stalls (nasdqn/grow.h).
    c->agent = nasdqn::AgentKind::kGrow;
  } else if (name == "race" || name == "random-race") {
    // Candidates trained side by side on one replay memory, compared on
    // common start states (nasdqn/race.h); random-race nominates uniformly.
    c->agent = nasdqn::AgentKind::kRace;
    c->race.nomination = name == "race" ? nasdqn::RaceNomination::kLearned : nasdqn::RaceNomination::kUniform;
  } else if (name == "small" || name == "medium" || name == "large") {
    c->agent = nasdqn::AgentKind::kFixed;
    c->fixed_arch = name == "small"    ? nasdqn::fixed_small()
                    : name == "medium" ? nasdqn::fixed_medium()
                                       : nasdqn::fixed_large();
  } else {
    return false;
  }
  return true;
}

bool is_known_agent(const std::string& name) {
  nasdqn::TrainerConfig c;
  return apply_agent(name, &c);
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
