// Runs the built `nasdqn` binary from app tests and captures what it did.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nasdqn_app_test {

struct Outcome {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh scratch directory under the build tree.
inline std::string scratch_dir(const std::string& name) {
  const std::string dir = std::string(NASDQN_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Newline-terminated lines in s (a one-line error message counts 1).
inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Runs `nasdqn <args>` through the shell; stderr and stdout to files.
// `env` ("NAME=value ..."), if given, is set for the command only;
// standard input is `input` (a file), /dev/null by default.
inline Outcome run_cli(const std::string& args, const std::string& work = NASDQN_TEST_TMP,
                       const std::string& env = "", const std::string& input = "/dev/null") {
  std::filesystem::create_directories(work);
  const std::string out = work + "/.stdout", err = work + "/.stderr";
  const std::string cmd = "cd '" + work + "' && " + env + (env.empty() ? "" : " ") + "'" +
                          std::string(NASDQN_APP_BINARY) + "' " + args + " >'" + out +
                          "' 2>'" + err + "' <'" + input + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

// Drops the last CSV column (wall_ms) of every line.
inline std::string without_last_column(const std::string& csv) {
  std::stringstream in(csv), out;
  std::string line;
  while (std::getline(in, line)) out << line.substr(0, line.rfind(',')) << "\n";
  return out.str();
}

}  // namespace nasdqn_app_test
