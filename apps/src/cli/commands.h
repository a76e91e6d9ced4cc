// The subcommands of `nasdqn`. Each takes the arguments after its name and
// returns the process exit code (0 ok, 1 failure, 2 bad input).
#pragma once

namespace nasdqn_app {

int cmd_run(int argc, char** argv, int first);
int cmd_train(int argc, char** argv, int first);
int cmd_study(int argc, char** argv, int first);
int cmd_report(int argc, char** argv, int first);
int cmd_simulate(int argc, char** argv, int first);
int cmd_selftest(int argc, char** argv, int first);
int cmd_bench(int argc, char** argv, int first);
int cmd_footprint(int argc, char** argv, int first);
int cmd_params(int argc, char** argv, int first);
int cmd_export(int argc, char** argv, int first);
int cmd_evaluate(int argc, char** argv, int first);
int cmd_act(int argc, char** argv, int first);
int cmd_optimal(int argc, char** argv, int first);

}  // namespace nasdqn_app
