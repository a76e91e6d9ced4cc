#include "report_agents.h"

#include <algorithm>
#include <cstddef>
#include <iterator>

#include "run_files.h"

namespace nasdqn_app {
namespace {

constexpr std::size_t kPaperAgentCount = std::size(kPaperAgents);

// Index in kPaperAgents, or kPaperAgentCount for any other name.
std::size_t paper_rank(const std::string& agent) {
  for (std::size_t i = 0; i < kPaperAgentCount; ++i) {
    if (agent == kPaperAgents[i]) return i;
  }
  return kPaperAgentCount;
}

// nas, random, small, medium, large.
const char* const kPaperColours[kPaperAgentCount] = {"#D55E00", "#0072B2", "#009E73", "#CC79A7", "#E69F00"};
const char* const kOtherColours[] = {"#56B4E9", "#7F7F7F", "#8C564B", "#332288", "#117733", "#AA4499"};

}  // namespace

bool agent_before(const std::string& a, const std::string& b) {
  const std::size_t ra = paper_rank(a), rb = paper_rank(b);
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
  if (agent == "nas") return "NAS-DQN";
  if (agent == "random") return "Random-NAS";
  if (agent == "small") return "Fixed small (2x32)";
  if (agent == "medium") return "Fixed medium (3x64)";
  if (agent == "large") return "Fixed large (4x128)";
  return agent;
}

std::string agent_colour(const std::string& agent, const std::vector<std::string>& all_agents) {
  const std::size_t rank = paper_rank(agent);
  if (rank < kPaperAgentCount) return kPaperColours[rank];
  std::size_t position = 0;
  for (const std::string& other : ordered_agents(all_agents)) {
    if (other == agent) break;
    if (paper_rank(other) == kPaperAgentCount) ++position;
  }
  return kOtherColours[position % std::size(kOtherColours)];
}

}  // namespace nasdqn_app
