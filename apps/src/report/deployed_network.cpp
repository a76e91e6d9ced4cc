#include "report/deployed_network.h"

#include <cmath>

#include "report/text_fields.h"
#include "run/agents.h"

namespace nasdqn_app {

bool parse_arch_text(const std::string& text, nasdqn::ArchConfig* out) {
  const std::size_t x = text.find('x');
  const std::size_t dash = text.find('-', x == std::string::npos ? 0 : x);
  if (x == std::string::npos || dash == std::string::npos) return false;
  unsigned long long layers = 0, units = 0;
  if (!parse_whole_text(text.substr(0, x), nasdqn::kMaxHiddenLayers, &layers) ||
      !parse_whole_text(text.substr(x + 1, dash - x - 1), nasdqn::kMaxUnits, &units)) {
    return false;
  }
  const std::string act = text.substr(dash + 1);
  nasdqn::ArchConfig c;
  c.layers = static_cast<std::uint16_t>(layers);
  c.units = static_cast<std::uint16_t>(units);
  if (act == "relu") {
    c.activation = nasdqn::Activation::kRelu;
  } else if (act == "tanh") {
    c.activation = nasdqn::Activation::kTanh;
  } else if (act == "lrelu" || act == "leaky_relu") {
    c.activation = nasdqn::Activation::kLeakyRelu;
  } else {
    return false;
  }
  if (!nasdqn::arch_validate(c).ok()) return false;
  *out = c;
  return true;
}

std::string fixed_agent_arch(const std::string& agent) {
  // The run loop's own table of agents, so the report cannot disagree with
  // what a fixed agent trains.
  nasdqn::TrainerConfig c;
  if (!apply_agent(agent, &c) || c.agent != nasdqn::AgentKind::kFixed) return "";
  return arch_label(c.fixed_arch);
}

void complete_deployed_network(const std::string& agent, std::string* arch, double* macs) {
  if (arch->empty()) *arch = fixed_agent_arch(agent);
  nasdqn::ArchConfig c;
  if (std::isnan(*macs) && parse_arch_text(*arch, &c)) *macs = static_cast<double>(nasdqn::arch_macs(c));
}

}  // namespace nasdqn_app
