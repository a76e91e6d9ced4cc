// The golden scenario's results as text: one line per agent with its hashes
// and switch count, one line per agent with every episode return as float
// bits, and the combined hash. tests/golden/golden_scenario.txt holds the
// reference text; tools/regen-golden rewrites it (a deliberate act whose
// diff must be explained in the commit).
#pragma once

#include <cstdint>
#include <string>

#include "nasdqn/golden.h"

namespace nasdqn_test {

struct GoldenRun {
  nasdqn::GoldenAgentResult agents[nasdqn::kGoldenAgentCount];
  std::uint32_t count = nasdqn::kGoldenAgentCount;  // agents run (the MCU profile runs 5)
  std::uint64_t combined = 0;
};

// Runs every agent of the scenario (kGoldenAgentCount) on `plant`.
bool run_golden(GoldenRun* out, nasdqn::PlantKind plant = nasdqn::PlantKind::kPendulum);

std::string golden_text(const GoldenRun& run);

// golden_text() of the CartPole run with tests/golden/cartpole_golden.txt's
// own header lines.
std::string cartpole_golden_text(const GoldenRun& run);

std::string hex64(std::uint64_t v);

}  // namespace nasdqn_test
