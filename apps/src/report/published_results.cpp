#include "report/published_results.h"

#include "report/report_format.h"

namespace nasdqn_app {

std::vector<PublishedResult> published_dqn_results(const std::string& id) {
  // rl-baselines3-zoo: benchmark.md (DQN rows, mean +- std of the final
  // policy's return) with the settings of hyperparams/dqn.yml; CleanRL: the
  // dqn.py page of its documentation (3 seeds).
  const std::string zoo = "rl-baselines3-zoo DQN (benchmark.md)";
  const std::string cleanrl = "CleanRL dqn.py (docs, 3 seeds)";
  const std::string zoo_net = "256x256 ReLU MLP, Adam";
  const std::string cleanrl_net = "120x84 ReLU MLP, Adam";
  if (id == "CartPole-v1") {
    return {{zoo, "50,000", zoo_net, 500.0, 0.0}, {cleanrl, "500,000", cleanrl_net, 488.7, 16.1}};
  }
  if (id == "Acrobot-v1") {
    return {{zoo, "100,000", zoo_net, -76.6, 11.8}, {cleanrl, "500,000", cleanrl_net, -91.5, 7.2}};
  }
  if (id == "MountainCar-v0") {
    return {{zoo, "120,000", zoo_net, -100.8, 9.9}, {cleanrl, "500,000", cleanrl_net, -195.0, 8.5}};
  }
  return {};
}

std::vector<std::string> published_table_header() { return {"published", "steps", "network", "mean ± std"}; }

std::vector<std::vector<std::string>> published_table_rows(const std::vector<PublishedResult>& results) {
  std::vector<std::vector<std::string>> rows;
  for (const PublishedResult& r : results) {
    rows.push_back({r.source, r.steps, r.network, fmt_num(r.mean) + " ± " + fmt_num(r.std)});
  }
  return rows;
}

}  // namespace nasdqn_app
