#include "run/rollouts.h"

#include "nasdqn/dqn.h"

namespace nasdqn_app {

std::vector<EpisodeOutcome> epsilon_rollouts(nasdqn::Policy& policy, const nasdqn::PendulumConfig& env,
                                             std::uint64_t seed, std::uint32_t episodes, float epsilon) {
  nasdqn::Rng starts = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kEvaluation);
  nasdqn::Rng explore = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kExploration);
  std::vector<EpisodeOutcome> out;
  for (std::uint32_t e = 0; e < episodes; ++e) {
    nasdqn::PendulumState state = nasdqn::pendulum_reset(env, starts);
    EpisodeOutcome o;
    o.theta0 = state.theta;
    o.omega0 = state.omega;
    float observation[nasdqn::kObservationSize];
    nasdqn::pendulum_observe(state, observation);
    for (std::uint32_t t = 0; t < env.horizon; ++t) {
      float q[nasdqn::kActionCount];
      const std::uint32_t action = nasdqn::dqn_select_action(policy.net, observation, epsilon, explore,
                                                             policy.scratch_a, policy.scratch_b, q);
      const nasdqn::PendulumStep step = nasdqn::pendulum_step_unchecked(env, &state, action);
      o.episode_return = o.episode_return + step.reward;
      for (int d = 0; d < nasdqn::kObservationSize; ++d) observation[d] = step.observation[d];
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace nasdqn_app
