#include "report/report_agents.h"

#include <algorithm>
#include <cstddef>
#include <iterator>

namespace nasdqn_app {
namespace {

struct KnownAgent {
  const char* name;
  const char* label;
  const char* colour;
};

// Report order. The paper's five keep their Okabe-Ito colours; the
// preserve+distill variants sit next to the agent they vary and take a
// colour of the same family (wine beside vermilion, sky blue beside blue)
// so the pairs read as pairs. The agents that pick a network for deployment
// come after the fixed networks they are compared with, in colours of Paul
// Tol's colour-blind-safe muted scheme that no other agent uses (olive,
// indigo, teal), so they stay apart from the seven above in every figure.
constexpr KnownAgent kKnownAgents[] = {
    {"nas", "NAS-DQN", "#D55E00"},
    {"nas-fp", "NAS-DQN (preserve+distill)", "#882255"},
    {"random", "Random-NAS", "#0072B2"},
    {"random-fp", "Random-NAS (preserve+distill)", "#56B4E9"},
    {"small", "Fixed small (2x32)", "#009E73"},
    {"medium", "Fixed medium (3x64)", "#CC79A7"},
    {"large", "Fixed large (4x128)", "#E69F00"},
    {"grow", "Grow on plateau", "#999933"},
    {"race", "Race at the same moment", "#332288"},
    {"random-race", "Random race", "#44AA99"},
};
constexpr std::size_t kKnownCount = std::size(kKnownAgents);
const char* const kOtherColours[] = {"#7F7F7F", "#8C564B", "#117733", "#AA4499", "#DDCC77", "#661100"};

// Index in kKnownAgents, or kKnownCount for any other name.
std::size_t known_rank(const std::string& agent) {
  for (std::size_t i = 0; i < kKnownCount; ++i) {
    if (agent == kKnownAgents[i].name) return i;
  }
  return kKnownCount;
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
  const std::size_t rank = known_rank(agent);
  return rank < kKnownCount ? std::string(kKnownAgents[rank].label) : agent;
}

bool agent_changes_architecture(const std::string& agent) {
  // grow climbs its ladder, race and random-race promote a challenger: both
  // change the trained network, as the searching agents do.
  for (const char* name : {"nas", "nas-fp", "random", "random-fp", "grow", "race", "random-race"}) {
    if (agent == name) return true;
  }
  return false;
}

std::string agent_colour(const std::string& agent, const std::vector<std::string>& all_agents) {
  const std::size_t rank = known_rank(agent);
  if (rank < kKnownCount) return kKnownAgents[rank].colour;
  std::size_t position = 0;
  for (const std::string& other : ordered_agents(all_agents)) {
    if (other == agent) break;
    if (known_rank(other) == kKnownCount) ++position;
  }
  return kOtherColours[position % std::size(kOtherColours)];
}

}  // namespace nasdqn_app
