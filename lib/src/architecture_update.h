// Lines 19-31 of Algorithm 1, the architecture update at the end of an
// interval: score, sample, and on a change of configuration the switch
// (build, transfer and distil per config.transfer, guard, prune).
// Internal to the trainer.
#pragma once

#include "distill.h"
#include "nasdqn/records.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// The probes' view of the trainer's buffers: Q_old of the network being
// replaced in probe_q_old, the candidate's in probe_q_new.
ProbeSet trainer_probes(const Trainer& trainer);

// Distillation's memory in the trainer: Adam's moments (null unless the
// transfer mode distils) and the probe box.
DistillMemory trainer_distill_memory(const Trainer& trainer);

// Makes the networks in pool slot `slot` the ones that act and learn: the
// one place a switch (here) and a growth (grow_update.cpp) hand over, so a
// new network also gets fresh optimizer moments (dqn.optimizer = adam).
void install_networks(Trainer& trainer, std::uint8_t slot, const MlpView& online, const MlpView& target);

// Lines 21-30 of Algorithm 1 for the agents that search the pool's space
// (nas, random, fixed): UpdateScore (unless `update_score` is false, as for
// Random-NAS), SampleArchitecture and the switch. Fills `rec`; returns
// whether the network was switched.
bool search_update(Trainer& trainer, DecisionRecord& rec, bool update_score);

// Runs the update (the interval must be complete), reports it to `sink`
// (bracketed by on_switch_begin/end, then on_decision) and returns whether
// the network was switched.
bool update_architecture(Trainer& trainer, const TrainerSink* sink);

}  // namespace nasdqn
