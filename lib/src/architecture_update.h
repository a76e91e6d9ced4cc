// Lines 19-31 of Algorithm 1, the architecture update at the end of an
// interval: score, sample, and on a change of configuration the switch
// (build, transfer and distil per config.transfer, guard, prune).
// Internal to the trainer.
#pragma once

#include "nasdqn/records.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Runs the update (the interval must be complete), reports it to `sink`
// (bracketed by on_switch_begin/end, then on_decision) and returns whether
// the network was switched.
bool update_architecture(Trainer& trainer, const TrainerSink* sink);

}  // namespace nasdqn
