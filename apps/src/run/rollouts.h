// Per-episode rollouts of a policy for diagnosis (`nasdqn evaluate
// --epsilon E --per-episode`): the start state and return of each episode,
// acting epsilon-greedily. With epsilon = 0 the actions, and so the
// returns, are exactly nasdqn::policy_evaluate's; epsilon > 0 tells a
// network that only fails when it acts greedily (a fixed point, such as
// hanging at the bottom of a swing-up) from one that cannot control.
#pragma once

#include <cstdint>
#include <vector>

#include "nasdqn/pendulum.h"
#include "nasdqn/policy.h"

namespace nasdqn_app {

struct EpisodeOutcome {
  float theta0 = 0.0f;
  float omega0 = 0.0f;
  float episode_return = 0.0f;
};

// Episode e starts from the e-th pendulum_reset draw of
// rng_for_stream(seed, kEvaluation); exploration draws come from
// rng_for_stream(seed, kExploration).
std::vector<EpisodeOutcome> epsilon_rollouts(nasdqn::Policy& policy, const nasdqn::PendulumConfig& env,
                                             std::uint64_t seed, std::uint32_t episodes, float epsilon);

}  // namespace nasdqn_app
