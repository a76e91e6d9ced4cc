#include "report/deployed_network.h"

#include <cmath>

#include "nasdqn/search_space.h"
#include "report/text_fields.h"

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
  // The library's fixed networks under the names run/agents.cpp gives them
  // (test_cost_plane checks the two agree). Not apply_agent itself: the
  // report's text side is also built without the run loop (tools/fuzz).
  const bool fixed = agent == "small" || agent == "medium" || agent == "large";
  if (!fixed) return "";
  const nasdqn::ArchConfig c = agent == "small"    ? nasdqn::fixed_small()
                               : agent == "medium" ? nasdqn::fixed_medium()
                                                   : nasdqn::fixed_large();
  char name[24];
  nasdqn::arch_name(c, name, sizeof name);
  return name;
}

void complete_deployed_network(const std::string& agent, std::string* arch, double* macs) {
  if (arch->empty()) *arch = fixed_agent_arch(agent);
  nasdqn::ArchConfig c;
  if (std::isnan(*macs) && parse_arch_text(*arch, &c)) *macs = static_cast<double>(nasdqn::arch_macs(c));
}

}  // namespace nasdqn_app
