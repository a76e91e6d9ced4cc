#include "report/report_agents.h"

#include <algorithm>
#include <cstddef>
#include <iterator>

#include "nasdqn/agents.h"

namespace nasdqn_app {
namespace {

// The library's presets (nasdqn/agents.h) carry each agent's label, its
// place in the report and its colour.
const char* const kOtherColours[] = {"#7F7F7F", "#8C564B", "#117733", "#AA4499", "#DDCC77", "#661100"};
constexpr std::size_t kUnknownRank = 255;

const nasdqn::AgentPreset* known(const std::string& agent) { return nasdqn::agent_preset_find(agent.c_str()); }

// The preset's report rank, or kUnknownRank for any other name.
std::size_t known_rank(const std::string& agent) {
  const nasdqn::AgentPreset* p = known(agent);
  return p != nullptr ? p->report_rank : kUnknownRank;
}

}  // namespace

bool agent_before(const std::string& a, const std::string& b) {
  const std::size_t ra = known_rank(a), rb = known_rank(b);
  if (ra != rb) return ra < rb;
  return a < b;
}

std::vector<std::string> ordered_agents(const std::vector<std::string>& names) {
  std::vector<std::string> out = names;
  std::sort(out.begin(), out.end(), agent_before);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string agent_label(const std::string& agent) {
  const nasdqn::AgentPreset* p = known(agent);
  return p != nullptr ? std::string(p->label) : agent;
}

bool agent_changes_architecture(const std::string& agent) {
  // grow climbs its ladder, race and random-race promote a challenger: both
  // change the trained network, as the searching agents do.
  const nasdqn::AgentPreset* p = known(agent);
  return p != nullptr && p->kind != nasdqn::AgentKind::kFixed;
}

std::string agent_colour(const std::string& agent, const std::vector<std::string>& all_agents) {
  const nasdqn::AgentPreset* p = known(agent);
  if (p != nullptr) return p->colour;
  std::size_t position = 0;
  for (const std::string& other : ordered_agents(all_agents)) {
    if (other == agent) break;
    if (known(other) == nullptr) ++position;
  }
  return kOtherColours[position % std::size(kOtherColours)];
}

}  // namespace nasdqn_app
