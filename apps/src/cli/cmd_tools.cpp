// The small subcommands: simulate, selftest, footprint, params, report.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "run/agents.h"
#include "nasdqn/golden.h"
#include "nasdqn/pendulum.h"
#include "run/owned_trainer.h"
#include "common/param_table.h"
#include "report/report.h"
#include "report/study.h"
#include "run/scenarios.h"
#include "common/text_parse.h"

namespace nasdqn_app {
namespace {

bool wants_help(Args& args) {
  return !args.done() && (args.peek() == "--help" || args.peek() == "-h");
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

namespace {

// Any built-in plant from an explicit state: one CSV row per step with the
// observation before the action, the action, the step's reward and how it
// ended, then the final observation.
int simulate_plant(const nasdqn::PlantConfig& plant, const std::vector<float>& values,
                   const std::vector<std::uint32_t>& actions) {
  const nasdqn::Status valid = nasdqn::plant_validate(plant);
  if (!valid.ok()) return usage_error("simulate", valid.message);
  const nasdqn::PlantSpec spec = nasdqn::plant_spec(plant);
  if (values.size() != spec.state_size) {
    return usage_error("simulate", std::string("--state takes ") + std::to_string(spec.state_size) + " values for " +
                                       spec.name + " (" + spec.observation_names + ")");
  }
  nasdqn::PlantState state;
  for (std::size_t k = 0; k < values.size(); ++k) state.x[k] = values[k];
  const nasdqn::Status s = nasdqn::plant_check_state(plant, state);
  if (!s.ok()) return usage_error("simulate", s.message);
  for (std::uint32_t a : actions) {
    if (a >= spec.action_count) {
      return usage_error("simulate", "action " + std::to_string(a) + " is not below " + spec.name + "'s " +
                                         std::to_string(spec.action_count) + " actions");
    }
  }
  float observation[nasdqn::kMaxObservationSize];
  nasdqn::plant_observe(plant, state, observation);
  const auto row = [&](std::size_t t) {
    std::string line = std::to_string(t);
    for (std::uint32_t d = 0; d < spec.observation_size; ++d) line += "," + format_float(observation[d]);
    return line;
  };
  std::string out = std::string("t,") + spec.observation_names + ",action,reward,terminated,truncated\n";
  for (std::size_t t = 0; t < actions.size(); ++t) {
    const nasdqn::PlantStep step = nasdqn::plant_step(plant, &state, actions[t]);
    out += row(t) + "," + std::to_string(actions[t]) + "," + format_float(step.reward) + "," +
           (step.terminated ? "1" : "0") + "," + (step.truncated ? "1" : "0") + "\n";
    for (std::uint32_t d = 0; d < spec.observation_size; ++d) observation[d] = step.observation[d];
    if ((step.terminated || step.truncated) && t + 1 < actions.size()) {
      return usage_error("simulate", "the episode ended at step " + std::to_string(t + 1) + " with " +
                                         std::to_string(actions.size() - t - 1) + " actions left");
    }
  }
  std::fputs((out + row(actions.size()) + ",,,,\n").c_str(), stdout);
  return kExitOk;
}

}  // namespace

int cmd_simulate(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  if (wants_help(args)) {
    std::fputs(
        "usage: nasdqn simulate --theta0 X --omega0 Y --actions a,b,c,... [--set env.NAME=V ...]\n"
        "       nasdqn simulate --plant NAME --state v1,v2,... --actions a,b,c,... [--set NAME.K=V ...]\n"
        "\n"
        "Steps the pendulum with the given actions (0, 1, 2 = torque -2, 0, +2) in the\n"
        "library's own float arithmetic and prints CSV t,theta,omega,action,reward: one row\n"
        "per step with the state before the action, then a final row with the last state.\n"
        "\n"
        "With --plant (pendulum, cartpole, mountaincar or acrobot), steps that plant from\n"
        "the state given (cartpole: x,x_dot,theta,theta_dot; mountaincar: position,velocity;\n"
        "acrobot: theta1,theta2,dtheta1,dtheta2; pendulum: theta,omega) and prints\n"
        "t,<observation...>,action,reward,terminated,truncated: one row per step with the\n"
        "observation before the action, then the final observation. Actions after the\n"
        "episode has ended are refused.\n",
        stdout);
    return kExitOk;
  }
  nasdqn::TrainerConfig config;
  float theta0 = 0, omega0 = 0;
  bool have_theta = false, have_omega = false, have_actions = false, have_plant = false, have_state = false;
  std::vector<std::uint32_t> actions;
  std::vector<float> values;
  while (!args.done()) {
    std::string v;
    bool missing = false;
    if (args.option("--theta0", &v, &missing)) {
      if (missing || !parse_f32(v, &theta0)) return usage_error("simulate", "--theta0 takes a number, got '" + v + "'");
      have_theta = true;
    } else if (args.option("--omega0", &v, &missing)) {
      if (missing || !parse_f32(v, &omega0)) return usage_error("simulate", "--omega0 takes a number, got '" + v + "'");
      have_omega = true;
    } else if (args.option("--plant", &v, &missing)) {
      if (missing || !nasdqn::plant_from_name(v.c_str(), &config.plant.kind)) {
        return usage_error("simulate", "--plant takes " + param_words("plant") + ", got '" + v + "'");
      }
      have_plant = true;
    } else if (args.option("--state", &v, &missing)) {
      std::vector<std::string> items;
      if (missing || !split_list(v, &items)) return usage_error("simulate", "--state takes a list like 0,0.01,0,0");
      for (const std::string& item : items) {
        float x = 0;
        if (!parse_f32(item, &x)) return usage_error("simulate", "state value '" + item + "' is not a number");
        values.push_back(x);
      }
      have_state = true;
    } else if (args.option("--actions", &v, &missing)) {
      std::vector<std::string> items;
      if (missing || !split_list(v, &items)) return usage_error("simulate", "--actions takes a list like 0,1,2");
      for (const std::string& item : items) {
        std::uint32_t a = 0;
        if (!parse_u32(item, &a)) return usage_error("simulate", "action '" + item + "' is not an action number");
        actions.push_back(a);
      }
      have_actions = true;
    } else if (args.option("--set", &v, &missing)) {
      std::string error;
      if (missing || !apply_set_arg(config, v, &error)) return usage_error("simulate", missing ? "--set needs name=value" : error);
    } else {
      return usage_error("simulate", "unknown option '" + args.peek() + "' (see nasdqn simulate --help)");
    }
  }
  if (have_plant || have_state) {
    if (have_theta || have_omega) return usage_error("simulate", "--plant/--state and --theta0/--omega0 exclude each other");
    if (!have_plant || !have_state || !have_actions) {
      return usage_error("simulate", "--plant, --state and --actions are required together");
    }
    return simulate_plant(config.plant, values, actions);
  }
  if (!have_theta || !have_omega || !have_actions) {
    return usage_error("simulate", "--theta0, --omega0 and --actions are required");
  }
  for (std::uint32_t a : actions) {
    if (a > 2) return usage_error("simulate", "action '" + std::to_string(a) + "' is not 0, 1 or 2");
  }
  nasdqn::PendulumConfig env = config.plant.pendulum;
  env.horizon = static_cast<std::uint32_t>(actions.size());
  nasdqn::Status s = nasdqn::pendulum_validate(env);
  if (!s.ok()) return usage_error("simulate", s.message);
  nasdqn::PendulumState state;
  s = nasdqn::pendulum_set_state(env, theta0, omega0, &state);
  if (!s.ok()) return usage_error("simulate", s.message);

  std::printf("t,theta,omega,action,reward\n");
  for (std::size_t t = 0; t < actions.size(); ++t) {
    const float theta = state.theta, omega = state.omega;
    nasdqn::PendulumStep out;
    s = nasdqn::pendulum_step(env, &state, actions[t], &out);
    if (!s.ok()) return usage_error("simulate", s.message);
    std::printf("%zu,%s,%s,%u,%s\n", t, format_float(theta).c_str(), format_float(omega).c_str(), actions[t],
                format_float(out.reward).c_str());
  }
  std::printf("%zu,%s,%s,,\n", actions.size(), format_float(state.theta).c_str(), format_float(state.omega).c_str());
  return kExitOk;
}

int cmd_selftest(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  if (wants_help(args)) {
    std::fputs(
        "usage: nasdqn selftest\n"
        "\n"
        "Runs the fixed golden scenario (every agent kind, short runs with switches)\n"
        "and prints `golden: <16 hex digits>`; exit 0 when it equals the value stored in\n"
        "tests/golden/golden_scenario.txt at build time, 1 otherwise.\n",
        stdout);
    return kExitOk;
  }
  if (!args.done()) return usage_error("selftest", "takes no arguments");
  const std::size_t bytes = nasdqn::golden_storage_bytes();
  const AlignedBlock block = aligned_block(bytes);
  nasdqn::GoldenAgentResult results[nasdqn::kGoldenAgentCount];
  for (std::uint32_t a = 0; a < nasdqn::kGoldenAgentCount; ++a) {
    const nasdqn::Status s = nasdqn::golden_run_agent(a, block.get(), bytes, &results[a]);
    if (!s.ok()) {
      std::fprintf(stderr, "nasdqn selftest: %s\n", s.message);
      return kExitFailure;
    }
  }
  const std::string got = hex64(nasdqn::golden_combined_hash(results, nasdqn::kGoldenAgentCount));
  std::printf("golden: %s\n", got.c_str());
  if (got != NASDQN_GOLDEN_HASH) {
    std::fprintf(stderr, "nasdqn selftest: MISMATCH, expected %s\n", NASDQN_GOLDEN_HASH);
    return kExitFailure;
  }
  return kExitOk;
}

int cmd_footprint(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  nasdqn::TrainerConfig config;
  while (!args.done()) {
    if (wants_help(args)) {
      std::fputs(
          "usage: nasdqn footprint [--agent NAME] [--set name=value ...]\n"
          "\nPrints the trainer's memory needs (bytes) for the configuration of one agent\n"
          "(default nas; as for `nasdqn run --agents`).\n",
          stdout);
      return kExitOk;
    }
    std::string v, error;
    bool missing = false;
    if (args.option("--set", &v, &missing)) {
      if (missing || !apply_set_arg(config, v, &error)) return usage_error("footprint", missing ? "--set needs name=value" : error);
    } else if (args.option("--agent", &v, &missing)) {
      if (missing || !apply_agent(v, &config)) {
        return usage_error("footprint", missing ? "--agent needs a name" : "unknown agent '" + v + "'");
      }
    } else {
      return usage_error("footprint", "unknown option '" + args.peek() + "'");
    }
  }
  nasdqn::TrainerFootprint fp;
  const nasdqn::Status s = nasdqn::trainer_footprint(config, &fp);
  if (!s.ok()) return usage_error("footprint", s.message);
  std::printf("| component | bytes |\n|---|---:|\n");
  std::printf("| networks pool | %zu |\n| gradient buffer | %zu |\n| activations | %zu |\n", fp.networks,
              fp.gradients, fp.activations);
  std::printf("| replay ring | %zu |\n| probes | %zu |\n", fp.replay, fp.probes);
  // Only a distilling transfer mode carves Adam's moments.
  if (fp.distillation > 0) std::printf("| distillation (Adam moments) | %zu |\n", fp.distillation);
  // Only the learner's Adam (dqn.optimizer = adam) carves its moments.
  if (fp.optimizer > 0) std::printf("| learner's Adam moments | %zu |\n", fp.optimizer);
  // Only grow keeps a network per rung (and its check's start states).
  if (fp.kept > 0) std::printf("| kept networks (one per grow rung) | %zu |\n", fp.kept);
  // Only the race carves its candidates (and their evaluation's start states).
  if (fp.race > 0) std::printf("| race candidates (K + 1 online + target networks) | %zu |\n", fp.race);
  std::printf("| **storage total** | **%zu** |\n", fp.total);
  std::printf("| Trainer struct | %zu |\n", sizeof(nasdqn::Trainer));
  std::printf("| largest network (floats) | %zu |\n", fp.max_params);
  return kExitOk;
}

int cmd_params(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  if (!args.done() && !wants_help(args)) return usage_error("params", "takes no arguments");
  std::printf("usage: nasdqn params\n\nParameters settable with --set name=value (run, train, simulate, footprint):\n");
  for (const ParamInfo& p : list_params()) std::printf("  %-34s %s\n", p.name.c_str(), p.help.c_str());
  return kExitOk;
}

int cmd_report(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  if (wants_help(args)) {
    std::fputs(
        "usage: nasdqn report DIR\n"
        "       nasdqn report --study DIR\n"
        "\n(Re)builds DIR/summary.{csv,md,json}, DIR/figures/*.svg and DIR/report.html from\n"
        "whatever run files are in DIR/runs, with the runs of other agents that a\n"
        "summary.json already in DIR keeps (agents with no run file there and not named in\n"
        "DIR/config.json; the configurations must agree but for agents, seeds and\n"
        "grow.*, deploy.*, race.*, select.*). A DIR with no run files is reported from\n"
        "its summary.json alone (no learning curves or architecture frequency then: they\n"
        "need the run files, and figures of them already in DIR are left as they are).\n"
        "\nWith --study, DIR is a `nasdqn study` directory: (re)builds DIR/study.{md,csv,html}\n"
        "and DIR/figures/{performance_profile,cost_plane}_*.svg from every scenario directory\n"
        "in it (balance, recover, swingup), each from its runs/ (with the runs its summary.json\n"
        "keeps, as above) or, where there are none, its summary.json (scenarios run elsewhere\n"
        "can be copied in as config.json + summary.json).\n",
        stdout);
    return kExitOk;
  }
  const bool study = !args.done() && args.peek() == std::string("--study");
  if (study) args.take();
  if (args.done()) return usage_error("report", "DIR is required");
  const std::string dir = args.take();
  if (!args.done()) return usage_error("report", "takes exactly one DIR");
  std::string error;
  if (study) {
    std::vector<std::string> present;
    for (const Scenario& scenario : scenarios()) {
      if (study_scenario_present(dir, scenario.name)) present.push_back(scenario.name);
    }
    if (present.empty()) {
      return usage_error("report", dir + " holds no scenario directory with runs/ or summary.json");
    }
    if (!build_study_report(dir, present, &error)) return usage_error("report", error);
    std::fprintf(stderr, "nasdqn report: wrote %s/study.html\n", dir.c_str());
    return kExitOk;
  }
  if (!build_report(dir, &error)) return usage_error("report", error);
  std::fprintf(stderr, "nasdqn report: wrote %s/report.html\n", dir.c_str());
  return kExitOk;
}

}  // namespace nasdqn_app
