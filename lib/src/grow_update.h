// The grow agent inside the trainer (nasdqn/grow.h): its start at init,
// its check at the end of each of its intervals, and the kept network its
// deployment rule picks. Internal to the trainer.
#pragma once

#include "nasdqn/records.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Draws the check's start states from the grow-evaluation stream and
// measures the random policy's return from them (trainer_init, kGrow).
void grow_start(Trainer& trainer);

// The check: evaluates the online network, keeps it as its rung's network
// when it is the rung's best so far, runs the plateau, ceiling and helped
// tests into `rec`, and grows one rung when they say so. Returns whether it
// grew.
bool grow_check(Trainer& trainer, DecisionRecord& rec);

// The rung whose kept network config.deploy picks, or -1 for the online
// network (the default, or nothing kept yet).
int grow_deployed_rung(const Trainer& trainer);

}  // namespace nasdqn
