// The network a run deploys, by shape and by cost per action: the shape
// name ("3x64-relu", as nasdqn::arch_name writes it) and its
// multiply-accumulates per forward pass (nasdqn::arch_macs), the
// compiler-independent cost of one action.
//
// A finished run's run.json names both ("deployed_arch", "deployed_macs").
// Runs written before it did, and the summaries made from them, name
// neither: for the fixed agents (small, medium, large) the shape is the
// agent's own, so it is derived from the agent; for the searching agents
// it depends on what the run chose, which only its run.json could say, so
// it stays unknown rather than guessed.
#pragma once

#include <string>

#include "nasdqn/arch.h"

namespace nasdqn_app {

// "3x64-relu", "2x32-tanh", "4x128-lrelu" (also "4x128-leaky_relu") into
// *out; false for anything else or a shape outside nasdqn::arch_validate.
bool parse_arch_text(const std::string& text, nasdqn::ArchConfig* out);

// The fixed network of a fixed agent ("small" -> "2x32-relu"), or "" for an
// agent whose network is not fixed by its name.
std::string fixed_agent_arch(const std::string& agent);

// Completes what a run's files say about its deployed network: an unknown
// shape ("") of a fixed agent becomes the agent's; an unknown cost (NaN)
// of a known shape becomes arch_macs of it. What the files say is kept.
void complete_deployed_network(const std::string& agent, std::string* arch, double* macs);

}  // namespace nasdqn_app
