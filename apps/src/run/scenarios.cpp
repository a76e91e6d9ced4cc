#include "run/scenarios.h"

#include "common/param_table.h"
#include "common/text_parse.h"

namespace nasdqn_app {
namespace {

Scenario pendulum_starts(const char* name, const char* summary, float init_theta, float init_omega) {
  return Scenario{name, summary,
                  {"env.init_theta=" + format_float(init_theta), "env.init_omega=" + format_float(init_omega)}};
}

}  // namespace

const std::vector<Scenario>& scenarios() {
  // The float nearest pi, so that U(-x, x) covers the circle (-pi, pi].
  static const std::vector<Scenario> kAll = {
      pendulum_starts("balance", "starts within 0.1 rad and 0.1 rad/s of upright (the paper's)", 0.1f, 0.1f),
      pendulum_starts("recover", "starts within 0.5 rad and 0.5 rad/s: let it swing, then catch it", 0.5f, 0.5f),
      pendulum_starts("swingup", "theta0 anywhere on the circle, omega0 within 0.1 rad/s", 3.14159274f, 0.1f),
      Scenario{"cartpole",
               "CartPole-v1 (Gymnasium's rules), SGD at 0.01, Huber band and clip 10, bootstrap at the time limit",
               {"plant=cartpole", "dqn.learning_rate=0.01", "dqn.huber_delta=10", "dqn.grad_clip=10",
                "dqn.bootstrap_on_time_limit=true"}},
      // rl-baselines3-zoo's MountainCar-v0 DQN settings (hyperparams/dqn.yml)
      // where the learner has them: gamma 0.98, a 10,000-transition replay,
      // batch 128, the target every 600 steps, epsilon to 0.07 over its
      // first 24,000 steps (0.978 per 200-step episode); CartPole's SGD band.
      Scenario{"mountaincar",
               "MountainCar-v0 (Gymnasium's rules), rl-baselines3-zoo's gamma, replay, batch, target and epsilon",
               {"plant=mountaincar", "dqn.gamma=0.98", "dqn.replay_capacity=10000", "dqn.batch_size=128",
                "dqn.target_sync_steps=600", "dqn.epsilon_decay=0.978", "dqn.epsilon_min=0.07",
                "dqn.learning_rate=0.01", "dqn.huber_delta=10", "dqn.grad_clip=10",
                "dqn.bootstrap_on_time_limit=true"}},
      // rl-baselines3-zoo's Acrobot-v1 DQN settings where the learner has
      // them: batch 128, the target every 250 steps, epsilon to 0.1 over its
      // first 12,000 steps (0.909 per 500-step episode); CartPole's SGD band.
      Scenario{"acrobot",
               "Acrobot-v1 (Gymnasium's rules), rl-baselines3-zoo's batch, target and epsilon",
               {"plant=acrobot", "dqn.batch_size=128", "dqn.target_sync_steps=250", "dqn.epsilon_decay=0.909",
                "dqn.epsilon_min=0.1", "dqn.learning_rate=0.01", "dqn.huber_delta=10", "dqn.grad_clip=10",
                "dqn.bootstrap_on_time_limit=true"}},
  };
  return kAll;
}

const Scenario* find_scenario(const std::string& name) {
  for (const Scenario& s : scenarios()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

std::string scenario_names() {
  std::string names;
  for (const Scenario& s : scenarios()) names += (names.empty() ? "" : ", ") + s.name;
  return names;
}

bool apply_scenario(const Scenario& scenario, nasdqn::TrainerConfig* config, std::string* error) {
  for (const std::string& kv : scenario.settings) {
    if (!apply_set_arg(*config, kv, error)) return false;
  }
  return true;
}

}  // namespace nasdqn_app
