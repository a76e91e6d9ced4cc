// `nasdqn evaluate`: greedy rollouts of an exported policy on the pendulum.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "report/report_format.h"
#include "cli/commands.h"
#include "common/param_table.h"
#include "run/policy_file.h"
#include "run/rollouts.h"
#include "common/text_parse.h"

namespace nasdqn_app {

int cmd_evaluate(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  std::string file;
  std::uint32_t episodes = nasdqn::kEvaluationEpisodes;
  std::uint64_t seed = nasdqn::kEvaluationSeed;
  float epsilon = 0.0f;
  bool per_episode = false;
  nasdqn::TrainerConfig config;  // only its env is used
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(
          "usage: nasdqn evaluate --policy FILE [--episodes N] [--seed K] [--set env.NAME=V ...]\n"
          "\n"
          "Greedy rollouts (epsilon = 0) of a policy blob (DIR/policies/*.policy, or the\n"
          "output of nasdqn export --format blob) on the pendulum: episode e starts from\n"
          "the e-th draw of pendulum_reset from rng_for_stream(K, RngStream::kEvaluation),\n"
          "theta0, omega0 ~ U(-0.1, 0.1), and runs the whole horizon (200 steps). Prints\n"
          "mean, population std, min and max of the returns (%.9g).\n"
          "  --episodes N      rollouts (default 100)\n"
          "  --seed K          evaluation seed (default 1, the fixed seed of the report's\n"
          "                    greedy_mean column)\n"
          "  --set env.NAME=V  a pendulum parameter (see nasdqn params), e.g. env.horizon=30\n"
          "  --epsilon E       act epsilon-greedily instead (exploration draws from the seed's\n"
          "                    exploration stream), E in [0, 1]: a network that does much\n"
          "                    better with a little exploration fails only when greedy\n"
          "  --per-episode     also print episode,theta0,omega0,return for every episode\n",
          stdout);
      return kExitOk;
    }
    std::string v, error;
    bool missing = false;
    if (args.option("--policy", &v, &missing)) {
      if (missing || v.empty()) return usage_error("evaluate", "--policy needs a file");
      file = v;
    } else if (args.option("--episodes", &v, &missing)) {
      if (missing || !parse_count("--episodes", v, &episodes, &error)) {
        return usage_error("evaluate", missing ? "--episodes needs a number" : error);
      }
    } else if (args.option("--seed", &v, &missing)) {
      if (missing || !parse_u64(v, &seed)) {
        return usage_error("evaluate", "--seed takes a whole number, got '" + (missing ? std::string() : v) + "'");
      }
    } else if (args.option("--epsilon", &v, &missing)) {
      if (missing || !parse_f32(v, &epsilon) || !(epsilon >= 0.0f && epsilon <= 1.0f)) {
        return usage_error("evaluate", "--epsilon takes a number in [0, 1], got '" + (missing ? std::string() : v) + "'");
      }
    } else if (args.flag("--per-episode")) {
      per_episode = true;
    } else if (args.option("--set", &v, &missing)) {
      if (missing || v.compare(0, 4, "env.") != 0) {
        return usage_error("evaluate", "--set takes env.NAME=V (only pendulum parameters), got '" + v + "'");
      }
      if (!apply_set_arg(config, v, &error)) return usage_error("evaluate", error);
    } else {
      return usage_error("evaluate", "unknown option '" + args.peek() + "' (see nasdqn evaluate --help)");
    }
  }
  if (file.empty()) return usage_error("evaluate", "--policy FILE is required");
  LoadedPolicy policy;
  std::string error;
  if (!load_policy_file(file, &policy, &error)) return usage_error("evaluate", error);
  if (policy.policy.plant == nasdqn::PlantKind::kExternal) {
    return usage_error("evaluate", "the policy is of a plant outside the library, which only that plant can run: "
                                   "answer its readings with nasdqn act --policy " + file);
  }
  nasdqn::Rng rng = nasdqn::rng_for_stream(seed, nasdqn::RngStream::kEvaluation);
  nasdqn::ReturnStats stats;
  const nasdqn::Status s = nasdqn::policy_evaluate(policy.policy, config.plant, rng, episodes, &stats);
  if (!s.ok()) return usage_error("evaluate", s.message);
  std::vector<EpisodeOutcome> outcomes;
  if (epsilon > 0.0f || per_episode) {
    outcomes = epsilon_rollouts(policy.policy, config.plant.pendulum, seed, episodes, epsilon);
    stats = nasdqn::ReturnStats{};
    for (const EpisodeOutcome& o : outcomes) nasdqn::return_stats_add(stats, o.episode_return);
  }
  char arch[24];
  nasdqn::arch_name(policy.policy.net.arch, arch, sizeof arch);
  std::printf("policy: %s (%s, %zu parameters)\n", file.c_str(), arch, nasdqn::param_count(policy.policy.net.arch));
  const std::string how = epsilon > 0.0f ? "epsilon-greedy (epsilon " + format_float(epsilon) + ")" : "greedy";
  std::printf("episodes: %u %s, seed %llu, horizon %u\n", episodes, how.c_str(), static_cast<unsigned long long>(seed),
              config.plant.pendulum.horizon);
  const std::string theta = shortest_float_text(format_float(config.plant.pendulum.init_theta));
  const std::string omega = shortest_float_text(format_float(config.plant.pendulum.init_omega));
  std::printf("start: theta0 ~ U(-%s, %s) rad, omega0 ~ U(-%s, %s) rad/s\n", theta.c_str(), theta.c_str(),
              omega.c_str(), omega.c_str());
  std::printf("mean_return: %s\n", format_float(stats.mean).c_str());
  std::printf("std_return: %s\n", format_float(nasdqn::return_stats_std(stats)).c_str());
  std::printf("min_return: %s\n", format_float(stats.min).c_str());
  std::printf("max_return: %s\n", format_float(stats.max).c_str());
  if (per_episode) {
    std::printf("episode,theta0,omega0,return\n");
    for (std::size_t e = 0; e < outcomes.size(); ++e) {
      std::printf("%zu,%s,%s,%s\n", e + 1, format_float(outcomes[e].theta0).c_str(),
                  format_float(outcomes[e].omega0).c_str(), format_float(outcomes[e].episode_return).c_str());
    }
  }
  return kExitOk;
}

}  // namespace nasdqn_app
