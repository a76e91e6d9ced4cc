// Test helper: a briefly trained network of every configuration of the
// paper's space (short DQN runs of a fixed agent), so transfer tests work on
// weights and biases that training moved, not on a fresh initialisation.
#pragma once

#include <vector>

#include "nasdqn/search_space.h"
#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

namespace nasdqn_test {

// A short, cheap schedule: 6 episodes of 40 steps, learning from 40
// transitions, batch 8 (about 200 updates per network), seeded per index.
inline nasdqn::TrainerConfig short_training(const nasdqn::ArchConfig& arch, std::uint64_t seed) {
  nasdqn::TrainerConfig c;
  c.agent = nasdqn::AgentKind::kFixed;
  c.fixed_arch = arch;
  c.seed = seed;
  c.total_episodes = 6;
  c.interval_episodes = 6;
  c.plant.pendulum.horizon = 40;
  c.dqn.batch_size = 8;
  c.dqn.replay_capacity = 400;
  c.dqn.learning_starts = 40;
  c.dqn.target_sync_steps = 25;
  c.dqn.learning_rate = 1e-2f;  // larger steps, so 200 updates move every weight visibly
  c.probe_states = 16;
  return c;
}

// The trained online parameters of every configuration of `space`, in
// space order.
inline std::vector<std::vector<float>> trained_networks(const nasdqn::SearchSpace& space) {
  std::vector<std::vector<float>> out;
  for (std::uint16_t k = 0; k < space.size; ++k) {
    TrainerBox box(short_training(space.configs[k], 100u + k));
    nasdqn::trainer_run(*box, nullptr);
    const nasdqn::MlpView& net = box->online;
    out.emplace_back(net.params, net.params + nasdqn::param_count(net.arch));
  }
  return out;
}

}  // namespace nasdqn_test
