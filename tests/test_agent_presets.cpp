// The table of named agents is the one place an agent is named: every name,
// label, report rank and colour is its own, the golden scenario's agents
// are its first nine, and applying a preset changes only what it says.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "nasdqn/agents.h"
#include "nasdqn/golden.h"

using namespace nasdqn;

TEST_CASE("agent presets: names, labels, ranks and colours are each their own") {
  std::size_t count = 0;
  const AgentPreset* presets = agent_presets(&count);
  REQUIRE(count >= kGoldenAgentCount);
  std::set<std::string> names, labels, colours;
  std::set<int> ranks;
  for (std::size_t k = 0; k < count; ++k) {
    const AgentPreset& p = presets[k];
    CAPTURE(p.name);
    CHECK(names.insert(p.name).second);
    CHECK(labels.insert(p.label).second);
    CHECK(colours.insert(p.colour).second);
    CHECK(ranks.insert(p.report_rank).second);
    CHECK(p.report_rank < count);
    CHECK(agent_preset_find(p.name) == &p);
    CHECK(agent_preset_index(p.name) == static_cast<int>(k));
    CHECK((p.kind == AgentKind::kFixed) == (p.shape != FixedShape::kNone));
  }
  for (std::uint32_t a = 0; a < kGoldenAgentCount; ++a) CHECK(std::string(golden_agent_name(a)) == presets[a].name);
  CHECK(agent_preset_find("fixed-small") == nullptr);
  CHECK(agent_preset_find(nullptr) == nullptr);
  CHECK(agent_preset_index("") == -1);
}

TEST_CASE("agent presets: applying one sets the kind, the shape, the transfer mode and the nomination only") {
  const FixedShapes shapes{ArchConfig{1, 8, Activation::kTanh}, ArchConfig{2, 16, Activation::kRelu},
                           ArchConfig{3, 24, Activation::kLeakyRelu}};
  TrainerConfig c;
  c.transfer.mode = TransferMode::kDistill;
  c.dqn.gamma = 0.5f;
  agent_preset_apply(*agent_preset_find("small"), shapes, c);
  CHECK(c.agent == AgentKind::kFixed);
  CHECK(c.fixed_arch == shapes.small);
  CHECK(c.transfer.mode == TransferMode::kDistill);  // left as the caller set it
  CHECK(c.dqn.gamma == 0.5f);
  agent_preset_apply(*agent_preset_find("large"), shapes, c);
  CHECK(c.fixed_arch == shapes.large);
  agent_preset_apply(*agent_preset_find("nas-fp"), shapes, c);
  CHECK(c.agent == AgentKind::kNasDqn);
  CHECK(c.transfer.mode == TransferMode::kPreserveDistill);
  CHECK(c.fixed_arch == shapes.large);  // not a fixed agent: untouched
  agent_preset_apply(*agent_preset_find("random-race"), shapes, c);
  CHECK(c.agent == AgentKind::kRace);
  CHECK(c.race.nomination == RaceNomination::kUniform);
  agent_preset_apply(*agent_preset_find("race"), shapes, c);
  CHECK(c.race.nomination == RaceNomination::kLearned);
}
