// Shared by the crash, I/O-fault and many-writers suites: a tiny run of the
// real binary, whole-directory snapshots to compare byte for byte, and the
// fault hook's count and trace output (platform/host/io_faults.h).
#pragma once

#include <doctest/doctest.h>
#include <unistd.h>

#include <functional>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace nasdqn_app_test {

// Small enough that a run makes a few hundred file calls in tens of
// milliseconds, big enough to switch architectures (interval 3), to write
// several checkpoints (every 2 episodes) and to end with a final switch.
// Episodes of 40 steps keep training cheap; a `run` whose report is part of
// the check passes 200, the paper's horizon, because on any other pendulum
// the report solves the optimal return for its threshold (report/yardstick.h),
// about 5 s under -O0 for every resume.
inline std::string crash_run_options(int horizon = 40) {
  return "--episodes 12 --interval 3 --set env.horizon=" + std::to_string(horizon) +
         " --set dqn.learning_starts=60 --set dqn.batch_size=16 --set dqn.replay_capacity=300 "
         "--set space.layers=1,2 --set space.units=8,16 --checkpoint-every 2";
}

// A scratch directory for suites that run the binary hundreds of times:
// on /dev/shm when there is one, because every checkpoint fsyncs and a
// disk's fsync costs milliseconds (the power-cut model does not need a
// real disk: it is simulated in the fault hook). One folder per build
// tree and process, so that two suites never share one.
inline std::string fast_scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory("/dev/shm", ec) || ::access("/dev/shm", W_OK) != 0) return scratch_dir(name);
  // Per process too: ctest -j runs a suite's short and long forms at once.
  static const std::string root = "/dev/shm/nasdqn-tests-" +
                                  std::to_string(std::hash<std::string>()(NASDQN_TEST_TMP)) + "-" +
                                  std::to_string(::getpid());
  // Removed when the suite exits, so that /dev/shm does not fill up.
  struct Cleanup {
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(root, ignored);
    }
  };
  static Cleanup cleanup;
  const std::string dir = root + "/" + name;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

// Frozen clock and memory figures: whole files, wall-time columns included,
// are then the same in every run of one configuration.
inline std::string frozen_env(const std::string& more = "") {
  return "NASDQN_TEST_FROZEN_MEASUREMENTS=1" + (more.empty() ? std::string() : " " + more);
}

// run.json's private_rss_mib_early is the memory sample of the process
// that ran episode 200 (run_one.h), -1 when that process was killed before
// writing it: a measurement of the invocation, like wall time, so it is
// masked. Everything else in run.json must match.
inline std::string mask_early_rss(std::string json) {
  const std::string key = "\"private_rss_mib_early\": ";
  const std::size_t at = json.find(key);
  if (at == std::string::npos) return json;
  const std::size_t end = json.find(',', at);
  return json.replace(at + key.size(), end - at - key.size(), "(masked)");
}

// Every file under `dir` by relative path, except the runs' lock files
// (they hold the pid of whoever ran last).
using DirSnapshot = std::map<std::string, std::string>;
inline DirSnapshot snapshot(const std::string& dir) {
  DirSnapshot files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel.size() > 5 && rel.compare(rel.size() - 5, 5, ".lock") == 0) continue;
    if (rel[0] == '.') continue;  // run_cli's captured stdout/stderr
    const bool run_json = rel.size() > 9 && rel.compare(rel.size() - 9, 9, "-run.json") == 0;
    files[rel] = run_json ? mask_early_rss(slurp(e.path().string())) : slurp(e.path().string());
  }
  return files;
}

// "" when equal, else the first difference, for a readable failure.
inline std::string first_difference(const DirSnapshot& want, const DirSnapshot& got) {
  for (const auto& kv : want) {
    const auto it = got.find(kv.first);
    if (it == got.end()) return kv.first + " is missing";
    if (it->second != kv.second) return kv.first + " differs";
  }
  for (const auto& kv : got) {
    if (want.find(kv.first) == want.end()) return kv.first + " is extra";
  }
  return "";
}

// The temporaries a write left behind (write_file_atomic's ".tmp." names).
inline std::vector<std::string> leftover_temps(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp") != std::string::npos) found.push_back(name);
  }
  return found;
}

// "nasdqn host: N file calls" from a run under NASDQN_TEST_IO_FAULT=count.
inline unsigned long file_calls(const Outcome& o) {
  const std::string key = "nasdqn host: ";
  const std::size_t at = o.err.rfind(key);
  REQUIRE(at != std::string::npos);
  return std::stoul(o.err.substr(at + key.size()));
}

// One line of NASDQN_TEST_IO_FAULT=trace: "nasdqn io N OP BYTES PATH".
struct TracedCall {
  unsigned long n = 0;
  std::string op;
  unsigned long bytes = 0;
  std::string path;
};
inline std::vector<TracedCall> traced_calls(const Outcome& o) {
  std::vector<TracedCall> calls;
  std::istringstream in(o.err);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("nasdqn io ", 0) != 0) continue;
    std::istringstream fields(line.substr(10));
    TracedCall c;
    fields >> c.n >> c.op >> c.bytes >> c.path;
    calls.push_back(c);
  }
  return calls;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The end of every crash and fault case: `resume` (with --out OUT added)
// when given, then DIR/OUT must equal `want` file for file with no
// temporary left, and is removed.
inline void check_result_and_clean(const std::string& dir, const std::string& out, const std::string& resume,
                                   const DirSnapshot& want) {
  if (!resume.empty()) {
    const Outcome resumed = run_cli(resume + " --out " + out, dir, frozen_env());
    CAPTURE(resumed.err);
    CHECK(resumed.exit_code == 0);
  }
  CHECK(first_difference(want, snapshot(dir + "/" + out)) == "");
  CHECK(leftover_temps(dir + "/" + out).empty());
  std::filesystem::remove_all(dir + "/" + out);
}

// The exit status of a process the shell saw die of SIGKILL.
constexpr int kKilledStatus = 128 + 9;

}  // namespace nasdqn_app_test
