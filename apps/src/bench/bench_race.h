// `nasdqn bench`'s race row: what the race agent's learning step costs.
// K + 1 networks that share one minibatch (one dqn_gather, then one
// dqn_learn each, as nasdqn/race.h trains its candidates) against the sum
// of their separate dqn_update costs (a gather each), on the same replay
// memory and networks.
#pragma once

#include <cstdint>
#include <vector>

#include "nasdqn/arch.h"

namespace nasdqn_app {

struct RaceBenchRow {
  std::vector<nasdqn::ArchConfig> shapes;  // the K + 1 candidates
  std::uint32_t batch = 0;
  double shared_us = 0;    // one gather + K + 1 learns, per step (median)
  double separate_us = 0;  // K + 1 dqn_update calls, per step (median)
  double ratio = 0;        // median over the pairs of shared / separate
  std::size_t pairs = 0;   // pairs of steps timed
};

// The race's default K = 3: 2x32, 3x64, 4x128 and 2x128 with activation
// `act`, batch 64 (the paper's), about `seconds` of timing in alternating
// steps of the two ways (the order swapped every other pair), so that
// frequency drift and other processes hit both alike.
RaceBenchRow bench_race(nasdqn::Activation act, double seconds);

}  // namespace nasdqn_app
