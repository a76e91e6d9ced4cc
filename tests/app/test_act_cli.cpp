// `nasdqn act`: an exported policy answering standard input line by line,
// exactly as the library's policy_act_checked answers the same values, with
// refused readings answered by the safe action and bad lines refused.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "common/text_parse.h"
#include "nasdqn/status.h"
#include "run/policy_file.h"

using namespace nasdqn_app_test;

namespace {

const std::string kPolicy = std::string(NASDQN_APP_TEST_DATA) + "/run-dir/policies/nas-fp-seed1.policy";

std::string write_input(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/input.txt";
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// What the library answers for one observation, in act's words.
std::string expected(nasdqn_app::LoadedPolicy& p, const std::vector<float>& observation) {
  std::uint32_t action = 0;
  std::vector<float> q(p.policy.net.arch.outputs);
  const nasdqn::Status s = nasdqn::policy_act_checked(p.policy, observation.data(), &action, q.data());
  std::string line = "action " + std::to_string(action) + " " + (s.ok() ? "ok" : nasdqn::status_code_name(s.code));
  if (s.ok()) {
    line += " q";
    for (const float v : q) line += " " + nasdqn_app::format_float(v);
  }
  return line;
}

}  // namespace

TEST_CASE("act answers every line as policy_act_checked does, refused readings with the safe action") {
  const std::string dir = scratch_dir("act_answers");
  nasdqn_app::LoadedPolicy policy;
  std::string error;
  REQUIRE(nasdqn_app::load_policy_file(kPolicy, &policy, &error));
  const std::vector<std::vector<float>> observations = {
      {1.0f, 0.0f, 0.0f}, {0.5f, 0.8660254f, 0.2f}, {-1.0f, 0.0f, 7.5f}, {0.0f, 1.0f, -3.0f},
      {2.0f, 0.0f, 0.0f},  // outside the pendulum's box
  };
  std::string input;
  for (const auto& o : observations) {
    input += nasdqn_app::format_float(o[0]) + " " + nasdqn_app::format_float(o[1]) + "," +
             nasdqn_app::format_float(o[2]) + "\n";
  }
  input += "nan 0 0\n";
  input += "0x1p+0 0x0p+0 0x0p+0\n";  // hexadecimal: 1, 0, 0 exactly
  const Outcome o = run_cli("act --policy '" + kPolicy + "' --q", dir, "", write_input(dir, input));
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  const std::vector<std::string> answers = lines_of(o.out);
  REQUIRE(answers.size() == observations.size() + 2);
  for (std::size_t k = 0; k < observations.size(); ++k) {
    CAPTURE(k);
    CHECK(answers[k] == expected(policy, observations[k]));
  }
  CHECK(answers[4] == "action " + std::to_string(nasdqn::policy_safe_action(policy.policy)) + " invalid_observation");
  CHECK(answers[5].find(" invalid_observation") != std::string::npos);
  CHECK(answers[6] == answers[0]);
  // Without --q, the action and its word only.
  const Outcome plain = run_cli("act --policy '" + kPolicy + "'", dir, "", write_input(dir, "1 0 0\n"));
  CHECK(plain.out == answers[0].substr(0, answers[0].find(" q")) + "\n");
}

TEST_CASE("act refuses a line of the wrong size or not numbers with one line and exit 2, after the answers before it") {
  const std::string dir = scratch_dir("act_bad_lines");
  for (const char* bad : {"1 0\n", "1 0 0 0\n", "1 x 0\n", "\n"}) {
    CAPTURE(bad);
    const Outcome o = run_cli("act --policy '" + kPolicy + "'", dir, "", write_input(dir, std::string("1 0 0\n") + bad));
    CHECK(o.exit_code == 2);
    CHECK(lines_of(o.out).size() == 1u);  // the good line was answered first
    CHECK(line_count(o.err) == 1);
    CHECK(o.err.find("line 2") != std::string::npos);
  }
  const Outcome none = run_cli("act", dir);
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("--policy FILE is required") != std::string::npos);
  const Outcome missing = run_cli("act --policy no-such.policy", dir);
  CHECK(missing.exit_code == 2);
  CHECK(line_count(missing.err) == 1);
  const Outcome empty = run_cli("act --policy '" + kPolicy + "'", dir);
  CHECK(empty.exit_code == 0);  // end of input at once: nothing to answer
  CHECK(empty.out.empty());
}
