// nasdqn: the host program that reproduces the paper's experiment.
#include <cstdio>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"

namespace {
const char* const kHelp =
    "usage: nasdqn <command> [options]   (nasdqn <command> --help for each)\n"
    "\n"
    "commands:\n"
    "  run        the paper's protocol (5 agents x 3 seeds x 2000 episodes) + report\n"
    "  train      exactly one run (agent, seed): the unit of a cluster sweep\n"
    "  study      scenario x agent x seed (default: 7 agents x 10 seeds on balance) + reports\n"
    "  report     (re)build summary, figures and report.html from a results directory\n"
    "  simulate   step the pendulum with given actions, print CSV\n"
    "  selftest   run the golden scenario and compare its hash with the stored one\n"
    "  bench      single-thread training throughput of the 9 ReLU shapes\n"
    "  footprint  memory the trainer needs for a configuration\n"
    "  params     every parameter settable with --set name=value\n"
    "  export     a finished run's final policy as a blob or a C++ header\n"
    "  evaluate   greedy rollouts of a policy blob: mean/std/min/max return\n"
    "  act        a policy blob answering observations from standard input, one per line\n"
    "  optimal    the pendulum's optimal expected return by dynamic programming\n";
}  // namespace

int main(int argc, char** argv) {
  using namespace nasdqn_app;
  if (argc < 2) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (command == "run") return cmd_run(argc, argv, 2);
  if (command == "train") return cmd_train(argc, argv, 2);
  if (command == "study") return cmd_study(argc, argv, 2);
  if (command == "report") return cmd_report(argc, argv, 2);
  if (command == "simulate") return cmd_simulate(argc, argv, 2);
  if (command == "selftest") return cmd_selftest(argc, argv, 2);
  if (command == "bench") return cmd_bench(argc, argv, 2);
  if (command == "footprint") return cmd_footprint(argc, argv, 2);
  if (command == "params") return cmd_params(argc, argv, 2);
  if (command == "export") return cmd_export(argc, argv, 2);
  if (command == "evaluate") return cmd_evaluate(argc, argv, 2);
  if (command == "act") return cmd_act(argc, argv, 2);
  if (command == "optimal") return cmd_optimal(argc, argv, 2);
  std::fprintf(stderr, "nasdqn: unknown command '%s' (see nasdqn --help)\n", command.c_str());
  return kExitUsage;
}
