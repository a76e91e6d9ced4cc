// The named agents: one table of presets, each a kind of agent (AgentKind)
// and the few configuration changes that make it this agent. The golden
// scenario, the microcontroller profile, the C API, the host app and its
// report all name agents through this table, so an agent is named once.
//
//   nas, random            NAS-DQN and Random-NAS over `space` (the paper)
//   small, medium, large   one fixed shape each (the paper's baselines)
//   nas-fp, random-fp      the same searches whose switches keep what was
//                          learned (transfer.mode = preserve+distill)
//   grow                   grows along grow.ladder when learning stalls
//   race, random-race      race.challengers + 1 candidates side by side,
//                          nominated by the learned controller or uniformly
//
// The first nine, in this order, are the golden scenario's agents
// (nasdqn/golden.h): a new agent comes last so their hashes stay.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/trainer.h"

namespace nasdqn {

// The three fixed shapes of a profile: the paper's 2x32, 3x64, 4x128 ReLU,
// or the microcontroller profile's own (nasdqn/mcu_profile.h).
struct FixedShapes {
  ArchConfig small = fixed_small();
  ArchConfig medium = fixed_medium();
  ArchConfig large = fixed_large();
};

enum class FixedShape : std::uint8_t { kNone = 0, kSmall = 1, kMedium = 2, kLarge = 3 };

struct AgentPreset {
  const char* name;   // "nas-fp": what --agents, run folders and reports call it
  const char* label;  // "NAS-DQN (preserve+distill)": the report's name for it
  AgentKind kind;
  FixedShape shape;            // kFixed: which of the profile's shapes it trains
  bool preserve_distill;       // its switches use transfer.mode = preserve+distill
  RaceNomination nomination;   // who nominates a race's challengers (read by kRace only)
  // The report's order and colour (Okabe-Ito for the paper's five and
  // their variants, Paul Tol's muted scheme for grow and the races, so
  // every figure tells them apart).
  std::uint8_t report_rank;
  const char* colour;
};

// The table, in its one order (the golden scenario's for the first nine).
const AgentPreset* agent_presets(std::size_t* count);

// The preset called `name`, or null.
const AgentPreset* agent_preset_find(const char* name);

// Its index in the table (the golden index for the first nine), or -1.
int agent_preset_index(const char* name);

// Makes `config` this agent: its kind, its fixed shape (kFixed), its
// transfer mode (when it sets one) and race.nomination. Everything else,
// transfer.mode of the agents that do not set it included, stays as the
// caller set it.
void agent_preset_apply(const AgentPreset& preset, const FixedShapes& shapes, TrainerConfig& config);

}  // namespace nasdqn
