#include "check_rollouts.h"

namespace nasdqn {
namespace {

PendulumState start_state(const float* starts, std::uint32_t e) {
  PendulumState s;
  s.theta = starts[2u * e];
  s.omega = starts[2u * e + 1u];
  s.t = 0;
  return s;
}

}  // namespace

float draw_check_starts(const TrainerConfig& config, std::uint32_t count, float* starts) {
  Rng rng = rng_for_stream(config.seed, RngStream::kGrowEvaluation);
  for (std::uint32_t e = 0; e < count; ++e) {
    const PendulumState s = pendulum_reset(config.env, rng);
    starts[2u * e] = s.theta;
    starts[2u * e + 1u] = s.omega;
  }
  ReturnStats random;
  for (std::uint32_t e = 0; e < count; ++e) {
    PendulumState s = start_state(starts, e);
    float episode_return = 0.0f;
    for (std::uint32_t step = 0; step < config.env.horizon; ++step) {
      const PendulumStep out = pendulum_step_unchecked(config.env, &s, rng_below(rng, kActionCount));
      episode_return = episode_return + out.reward;
    }
    return_stats_add(random, episode_return);
  }
  return random.mean;
}

ReturnStats evaluate_from_starts(const Trainer& t, const MlpView& net, const float* starts, std::uint32_t count) {
  Policy policy;
  policy.net = net;
  policy.scratch_a = t.work.scratch_a;  // batch x width floats: room for one row
  policy.scratch_b = t.work.scratch_b;
  ReturnStats stats;
  for (std::uint32_t e = 0; e < count; ++e) {
    return_stats_add(stats, policy_rollout(policy, t.config.env, start_state(starts, e)));
  }
  return stats;
}

}  // namespace nasdqn
