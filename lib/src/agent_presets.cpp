#include "nasdqn/agents.h"

#include "names_equal.h"

namespace nasdqn {
namespace {

using K = AgentKind;
using S = FixedShape;
constexpr RaceNomination kLearned = RaceNomination::kLearned;
constexpr RaceNomination kUniform = RaceNomination::kUniform;

constexpr AgentPreset kPresets[] = {
    {"nas", "NAS-DQN", K::kNasDqn, S::kNone, false, kLearned, 0, "#D55E00"},
    {"random", "Random-NAS", K::kRandomNas, S::kNone, false, kLearned, 2, "#0072B2"},
    {"small", "Fixed small (2x32)", K::kFixed, S::kSmall, false, kLearned, 4, "#009E73"},
    {"medium", "Fixed medium (3x64)", K::kFixed, S::kMedium, false, kLearned, 5, "#CC79A7"},
    {"large", "Fixed large (4x128)", K::kFixed, S::kLarge, false, kLearned, 6, "#E69F00"},
    {"nas-fp", "NAS-DQN (preserve+distill)", K::kNasDqn, S::kNone, true, kLearned, 1, "#882255"},
    {"grow", "Grow on plateau", K::kGrow, S::kNone, false, kLearned, 7, "#999933"},
    {"race", "Race at the same moment", K::kRace, S::kNone, false, kLearned, 8, "#332288"},
    {"random-race", "Random race", K::kRace, S::kNone, false, kUniform, 9, "#44AA99"},
    {"random-fp", "Random-NAS (preserve+distill)", K::kRandomNas, S::kNone, true, kLearned, 3, "#56B4E9"},
};

}  // namespace

const AgentPreset* agent_presets(std::size_t* count) {
  *count = sizeof kPresets / sizeof kPresets[0];
  return kPresets;
}

int agent_preset_index(const char* name) {
  if (name == nullptr) return -1;
  for (std::size_t k = 0; k < sizeof kPresets / sizeof kPresets[0]; ++k) {
    if (names_equal(kPresets[k].name, name)) return static_cast<int>(k);
  }
  return -1;
}

const AgentPreset* agent_preset_find(const char* name) {
  const int k = agent_preset_index(name);
  return k < 0 ? nullptr : &kPresets[k];
}

void agent_preset_apply(const AgentPreset& p, const FixedShapes& shapes, TrainerConfig& c) {
  c.agent = p.kind;
  if (p.shape == FixedShape::kSmall) c.fixed_arch = shapes.small;
  if (p.shape == FixedShape::kMedium) c.fixed_arch = shapes.medium;
  if (p.shape == FixedShape::kLarge) c.fixed_arch = shapes.large;
  if (p.preserve_distill) c.transfer.mode = TransferMode::kPreserveDistill;
  c.race.nomination = p.nomination;  // read by the race agents only
}

}  // namespace nasdqn
