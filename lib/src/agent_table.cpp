#include "agent_table.h"

namespace nasdqn {
namespace {

// Indexed by AgentKind; each entry is defined in its agent's file.
const AgentOps* const kAgentOps[kAgentKindCount] = {&kNasOps, &kRandomOps, &kFixedOps, &kGrowOps, &kRaceOps};
const AgentCheckpointOps* const kAgentCheckpointOps[kAgentKindCount] = {
    &kPoolCheckpointOps, &kPoolCheckpointOps, &kPoolCheckpointOps, &kGrowCheckpointOps, &kRaceCheckpointOps};

static_assert(static_cast<int>(AgentKind::kNasDqn) == 0 && static_cast<int>(AgentKind::kRandomNas) == 1 &&
                  static_cast<int>(AgentKind::kFixed) == 2 && static_cast<int>(AgentKind::kGrow) == 3 &&
                  static_cast<int>(AgentKind::kRace) == 4,
              "the table follows AgentKind");

}  // namespace

// The kind is validated before any operation runs (trainer_config_validate
// checks it first).
const AgentOps& agent_ops(AgentKind kind) { return *kAgentOps[static_cast<int>(kind)]; }

const AgentCheckpointOps& agent_checkpoint_ops(AgentKind kind) { return *kAgentCheckpointOps[static_cast<int>(kind)]; }

}  // namespace nasdqn
