// `nasdqn act`: an exported policy answering observations read from
// standard input, so that any program can run it without linking.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "common/text_parse.h"
#include "host/host.h"
#include "run/policy_file.h"

namespace nasdqn_app {

int cmd_act(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  if (!args.done() && (args.peek() == "--help" || args.peek() == "-h")) {
    std::fputs(
        "usage: nasdqn act --policy FILE [--q]\n"
        "\n"
        "Reads observations from standard input, one per line (the policy's plant's\n"
        "values, separated by spaces or commas; decimal or hexadecimal floats), and\n"
        "answers each with one line on standard output, flushed at once:\n"
        "  action <a> ok                 the greedy action\n"
        "  action <a> ok q <q0> <q1> ...  with --q, and its Q-values (exact: nine digits)\n"
        "  action <safe> <status>        a reading the policy's observation check refuses\n"
        "                                (NaN, Inf, outside the plant's box): the plant's\n"
        "                                safe action and the status word\n"
        "A line that is not the policy's number of values, or not numbers, is bad input:\n"
        "one line on standard error, exit 2. End of input ends the run (exit 0).\n",
        stdout);
    return kExitOk;
  }
  std::string file;
  bool with_q = false;
  while (!args.done()) {
    std::string v;
    bool missing = false;
    if (args.option("--policy", &v, &missing)) {
      if (missing || v.empty()) return usage_error("act", "--policy needs a file");
      file = v;
    } else if (args.flag("--q")) {
      with_q = true;
    } else {
      return usage_error("act", "unknown option '" + args.peek() + "' (see nasdqn act --help)");
    }
  }
  if (file.empty()) return usage_error("act", "--policy FILE is required");
  LoadedPolicy loaded;
  std::string error;
  if (!load_policy_file(file, &loaded, &error)) return usage_error("act", error);
  nasdqn::Policy& policy = loaded.policy;
  const std::uint32_t inputs = policy.net.arch.inputs;
  const std::uint32_t outputs = policy.net.arch.outputs;
  std::vector<float> observation;
  std::vector<float> q(outputs);
  std::string line;
  for (std::size_t number = 1; nasdqn_host::read_stdin_line(&line); ++number) {
    const std::string where = "line " + std::to_string(number);
    if (!parse_number_line(line, &observation)) return usage_error("act", where + ": not a list of numbers: '" + line + "'");
    if (observation.size() != inputs) {
      return usage_error("act", where + ": " + std::to_string(observation.size()) + " values, the policy takes " +
                                    std::to_string(inputs));
    }
    std::uint32_t action = 0;
    const nasdqn::Status s = nasdqn::policy_act_checked(policy, observation.data(), &action, q.data());
    std::string answer = "action " + std::to_string(action) + " " + (s.ok() ? "ok" : nasdqn::status_code_name(s.code));
    if (s.ok() && with_q) {
      answer += " q";
      for (const float v : q) answer += " " + format_float(v);
    }
    if (!nasdqn_host::write_stdout_line(answer)) return usage_error("act", "cannot write to standard output");
  }
  return kExitOk;
}

}  // namespace nasdqn_app
