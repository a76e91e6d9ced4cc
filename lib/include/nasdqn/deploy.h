// Which network a run deploys, for the agents that keep the networks they
// passed through (grow).
//
// Default: the network the run ends with (trainer_trained_network).
// best_evaluated: the kept network with the best training evaluation (as
//   Stable-Baselines3's EvalCallback keeps its best model): a learner that
//   oscillates can end on a bad snapshot.
// smallest_within = X (percent, 0 = off): among the kept networks (each
//   rung's best-evaluated one), the smallest whose training evaluation e
//   satisfies  e >= best - X/100 x (best - random),  where best is the best
//   kept evaluation and random the uniformly random policy's return from
//   the same start states. A share of the gap to random, not of the return
//   itself, so the rule still means something when returns are negative
//   (swing-up): X = 2 asks for 98% of what the best network gains over
//   acting at random. When best <= random the gap is empty and the rule
//   picks the best. It takes precedence over best_evaluated.
// Every evaluation here is the trainer's own (the grow-evaluation stream),
// never the report's: the report then measures the chosen network on start
// states the choice never saw.
#pragma once

#include "nasdqn/status.h"

namespace nasdqn {

struct DeployConfig {
  float smallest_within = 0.0f;  // X in percent, [0, 100]; 0 = off
  bool best_evaluated = false;
};

Status deploy_config_validate(const DeployConfig& config);

// The rule over `count` candidates in size order (smallest first): evals[k]
// the training evaluation of candidate k, kept[k] whether it exists. Returns
// the index the rule picks, or -1 when neither rule is on or nothing is
// kept. smallest_within as above; otherwise best_evaluated (the best,
// the smaller on ties).
int deploy_pick(const DeployConfig& config, const float* evals, const bool* kept, int count, float random_return);

}  // namespace nasdqn
