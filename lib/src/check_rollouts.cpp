#include "check_rollouts.h"

namespace nasdqn {
namespace {

PlantState start_state(const float* starts, std::uint32_t state_size, std::uint32_t e) {
  PlantState s;
  for (std::uint32_t k = 0; k < state_size; ++k) s.x[k] = starts[state_size * e + k];
  s.t = 0;
  return s;
}

}  // namespace

Status check_rollouts_possible(const TrainerConfig& config, const char* agent_message) {
  return plant_simulated(config.plant) ? ok_status() : make_error(StatusCode::kInvalidArgument, agent_message);
}

float draw_check_starts(const TrainerConfig& config, std::uint32_t count, float* starts) {
  const std::uint32_t state_size = plant_spec(config.plant).state_size;
  const std::uint32_t actions = plant_spec(config.plant).action_count;
  Rng rng = rng_for_stream(config.seed, RngStream::kGrowEvaluation);
  for (std::uint32_t e = 0; e < count; ++e) {
    const PlantState s = plant_reset(config.plant, rng);
    for (std::uint32_t k = 0; k < state_size; ++k) starts[state_size * e + k] = s.x[k];
  }
  ReturnStats random;
  for (std::uint32_t e = 0; e < count; ++e) {
    PlantState s = start_state(starts, state_size, e);
    float episode_return = 0.0f;
    for (bool over = false; !over;) {
      const PlantStep out = plant_step(config.plant, &s, rng_below(rng, actions));
      episode_return = episode_return + out.reward;
      over = out.terminated || out.truncated;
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
  const std::uint32_t state_size = plant_spec(t.config.plant).state_size;
  ReturnStats stats;
  for (std::uint32_t e = 0; e < count; ++e) {
    return_stats_add(stats, policy_rollout(policy, t.config.plant, start_state(starts, state_size, e)));
  }
  return stats;
}

}  // namespace nasdqn
