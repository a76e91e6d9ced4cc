// The race agent inside the trainer (nasdqn/race.h): its start at init,
// its candidates' learning step and target sync, the evaluation at the end
// of each of its intervals (promotion, then nomination), and the candidate
// its deployment rule picks. Internal to the trainer.
#pragma once

#include "nasdqn/records.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Draws the evaluation's start states, seats the smallest configuration as
// the incumbent and nominates the K challengers, every network from a
// fresh initialisation (trainer_init, kRace).
void race_start(Trainer& trainer);

// One minibatch from the replay memory, then one Double-DQN step of every
// candidate on it: the incumbent first, then the others in slot order.
// The incumbent's loss, and whether every candidate's TD errors were finite.
DqnLearnResult race_learn(Trainer& trainer);
// Whether every candidate's parameters are finite.
bool race_params_finite(const Trainer& trainer);

// Every candidate's target network <- its online network.
void race_sync_targets(Trainer& trainer);

// The evaluation: every candidate from the common start states, the scores
// to the learned controller, the best score seated as the incumbent, and
// (unless the run is finished) a new nominee in every other slot but the
// dethroned incumbent's. Fills `rec`; returns whether the incumbent changed.
bool race_check(Trainer& trainer, DecisionRecord& rec);

// The slot whose network config.deploy picks among the latest evaluation's
// candidates, or -1 for the incumbent (the default, or nothing evaluated).
int race_deployed_slot(const Trainer& trainer);

}  // namespace nasdqn
