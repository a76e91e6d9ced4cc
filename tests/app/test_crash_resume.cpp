// The crash property, checked at points spread over the whole run rather
// than at two hand-picked ones: after SIGKILL (or a simulated power cut) at any instant
// of `nasdqn run` or `nasdqn train`, `--resume` finishes the runs and every
// file of the result (CSVs, decisions, run.json, checkpoints, policies,
// report, figures) is byte-identical to an uninterrupted run's. The frozen
// clock hook makes the wall-time columns comparable too.
//
// The kills are placed through the fault hook (kill@N: SIGKILL at the N-th
// file call, half of the bytes of a write first), spread over the whole
// run, plus named cases (before the first architecture update, inside a
// checkpoint's, an episode row's and report.html's write), plus wall-clock
// SIGKILLs from outside. NASDQN_CRASH_SWEEP=all (ctest app_test_crash_resume_long) kills
// at every single call instead of a spread; NASDQN_CRASH_SWEEP=light (set by
// CMake for -O0 and sanitizer builds, where each of the hundred processes
// takes seconds) kills at a quarter of the spread, the named cases kept.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "crash_harness.h"
#include "json_text.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

std::string sweep_mode() {
  const char* v = std::getenv("NASDQN_CRASH_SWEEP");
  return v != nullptr ? std::string(v) : std::string();
}

bool sweep_everything() { return sweep_mode() == "all"; }

// How many evenly spread kill points a case gets: `full` in optimised
// builds, a quarter (at least 3: the first call, one inside, the last) in
// the light sweep.
unsigned spread_of(unsigned full) { return sweep_mode() == "light" ? std::max(3u, full / 4) : full; }

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The call numbers to kill at: every call, or `spread` of them evenly over
// the run plus the named ones.
std::vector<unsigned long> kill_points(unsigned long total, unsigned spread, const std::vector<unsigned long>& named) {
  std::vector<unsigned long> points;
  if (sweep_everything()) {
    for (unsigned long n = 1; n <= total; ++n) points.push_back(n);
    return points;
  }
  for (unsigned k = 0; k < spread; ++k) points.push_back(1 + k * (total - 1) / (spread - 1));
  for (unsigned long n : named) points.push_back(n);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

struct NamedPoints {
  unsigned long before_first_update = 0;  // a checkpoint exists, no decision row yet
  unsigned long mid_checkpoint = 0;       // inside the second checkpoint's write
  unsigned long mid_csv_line = 0;         // inside an episode row's write
  unsigned long mid_report = 0;           // inside report.html's write
};

// Finds the named cases in a trace of the uninterrupted run.
NamedPoints find_named(const std::vector<TracedCall>& calls, const std::string& stem) {
  NamedPoints p;
  bool checkpointed = false;
  unsigned checkpoint_writes = 0, row_writes = 0;
  for (const TracedCall& c : calls) {
    if (c.op == "rename" && ends_with(c.path, "/" + stem + ".ckpt")) checkpointed = true;
    if (c.op == "write" && ends_with(c.path, "/runs/" + stem + ".csv")) {
      ++row_writes;  // the first is the header
      if (checkpointed && p.before_first_update == 0) p.before_first_update = c.n;
      if (row_writes == 6) p.mid_csv_line = c.n;
    }
    if (c.op == "write" && contains(c.path, stem + ".ckpt.tmp.") && ++checkpoint_writes == 2) p.mid_checkpoint = c.n;
    if (c.op == "write" && contains(c.path, "report.html.tmp.") && p.mid_report == 0) p.mid_report = c.n;
  }
  return p;
}

// Kills `command --out D` at call n (how: "kill" or "powercut"), resumes
// it, and checks the result against `want`. `resume` is the command that
// continues it (with --out D appended).
void kill_and_resume(const std::string& dir, const std::string& command, const std::string& resume,
                     const std::string& how, unsigned long n, const DirSnapshot& want) {
  const std::string out = how + std::to_string(n);
  CAPTURE(how);
  CAPTURE(n);
  const Outcome killed = run_cli(command + " --out " + out, dir, frozen_env("NASDQN_TEST_IO_FAULT=" + how + "@" +
                                                                            std::to_string(n)));
  CHECK(killed.exit_code == kKilledStatus);
  check_result_and_clean(dir, out, resume, want);
}

}  // namespace

TEST_CASE("kill -9 at any file call of `nasdqn run`, then --resume: byte-identical to an uninterrupted run") {
  const std::string dir = fast_scratch_dir("crash_run");
  const std::string command = std::string("run --agents nas,small --seeds 1 --jobs 1 ") + crash_run_options(200);
  const Outcome ref = run_cli(command + " --out ref", dir, frozen_env("NASDQN_TEST_IO_FAULT=trace"));
  REQUIRE(ref.exit_code == 0);
  const std::vector<TracedCall> calls = traced_calls(ref);
  REQUIRE(calls.size() == file_calls(ref));
  const DirSnapshot want = snapshot(dir + "/ref");
  REQUIRE(want.count("report.html") == 1);

  const NamedPoints named = find_named(calls, "nas-seed1");
  REQUIRE(named.before_first_update > 0);
  REQUIRE(named.mid_checkpoint > 0);
  REQUIRE(named.mid_csv_line > 0);
  REQUIRE(named.mid_report > 0);

  SUBCASE("the named cases leave what they should before the resume") {
    // Before the first architecture update: the decisions file has only
    // its header (an empty one would make the resume refuse the run).
    const std::string out = "named";
    REQUIRE(run_cli(command + " --out " + out, dir,
                    frozen_env("NASDQN_TEST_IO_FAULT=kill@" + std::to_string(named.before_first_update)))
                .exit_code == kKilledStatus);
    CHECK(slurp(dir + "/named/runs/nas-seed1-decisions.csv").find('\n') + 1 ==
          slurp(dir + "/named/runs/nas-seed1-decisions.csv").size());
    CHECK(run_cli(command + " --resume --out " + out, dir, frozen_env()).exit_code == 0);
    CHECK(first_difference(want, snapshot(dir + "/named")) == "");
    fs::remove_all(dir + "/named");
    // Mid-CSV line: the file ends in half a row.
    REQUIRE(run_cli(command + " --out named", dir,
                    frozen_env("NASDQN_TEST_IO_FAULT=kill@" + std::to_string(named.mid_csv_line)))
                .exit_code == kKilledStatus);
    const std::string torn = slurp(dir + "/named/runs/nas-seed1.csv");
    CHECK(torn.back() != '\n');
    fs::remove_all(dir + "/named");
    // Mid-checkpoint: a torn temporary beside the previous checkpoint.
    REQUIRE(run_cli(command + " --out named", dir,
                    frozen_env("NASDQN_TEST_IO_FAULT=kill@" + std::to_string(named.mid_checkpoint)))
                .exit_code == kKilledStatus);
    CHECK(leftover_temps(dir + "/named").size() == 1);
    CHECK(fs::exists(dir + "/named/checkpoints/nas-seed1.ckpt"));
    fs::remove_all(dir + "/named");
  }

  SUBCASE("kill at calls spread over the whole run and at the named ones") {
    const std::vector<unsigned long> points =
        kill_points(calls.size(), spread_of(48),
                    {named.before_first_update, named.mid_checkpoint, named.mid_csv_line, named.mid_report});
    CHECK(points.size() >= spread_of(48) * 5 / 6);
    MESSAGE("killing at " << points.size() << " of " << calls.size() << " file calls");
    for (unsigned long n : points) kill_and_resume(dir, command, command + " --resume", "kill", n, want);
  }

  SUBCASE("a power cut (unsynced rows lost) at calls spread over the run") {
    // Every fourth of the spread: the rows a checkpoint covers were synced
    // before it, so losing the page cache never leaves a checkpoint that
    // covers missing rows.
    const std::vector<unsigned long> points = kill_points(calls.size(), spread_of(12), {named.mid_checkpoint});
    for (unsigned long n : points) kill_and_resume(dir, command, command + " --resume", "powercut", n, want);
  }
}

TEST_CASE("kill -9 at any file call of `nasdqn train` (the shared directory's config.json included)") {
  const std::string dir = fast_scratch_dir("crash_train");
  const std::string command = std::string("train --agent nas --seed 1 ") + crash_run_options();
  const Outcome ref = run_cli(command + " --out ref", dir, frozen_env("NASDQN_TEST_IO_FAULT=count"));
  REQUIRE(ref.exit_code == 0);
  const unsigned long total = file_calls(ref);
  const DirSnapshot want = snapshot(dir + "/ref");
  // train --resume takes the same options as the run it continues.
  for (unsigned long n : kill_points(total, spread_of(16), {})) kill_and_resume(dir, command, command + " --resume", "kill", n, want);
}

TEST_CASE("after a kill -9, run.json holds the seconds up to the last checkpoint, and --resume adds to them") {
  // A run killed without warning resumes from its last checkpoint; its
  // train_seconds must count the time of the work that checkpoint keeps,
  // not start again from zero (a study's training-time column would then
  // undercount every run that was ever killed). The clock runs here.
  const std::string dir = fast_scratch_dir("crash_seconds");
  const std::string command = std::string("train --agent small --seed 1 ") + crash_run_options();
  const Outcome ref = run_cli(command + " --out ref", dir, "NASDQN_TEST_IO_FAULT=trace");
  REQUIRE(ref.exit_code == 0);
  // The call after the third run.json written during the run: checkpoints
  // at episodes 2, 4 and 6 are behind it.
  unsigned long after_third = 0;
  unsigned renames = 0;
  for (const TracedCall& c : traced_calls(ref)) {
    if (c.op == "rename" && ends_with(c.path, "/runs/small-seed1-run.json") && ++renames == 3) after_third = c.n + 1;
  }
  REQUIRE(after_third > 0);
  REQUIRE(run_cli(command + " --out cut", dir, "NASDQN_TEST_IO_FAULT=kill@" + std::to_string(after_third)).exit_code ==
          kKilledStatus);
  const std::string json = dir + "/cut/runs/small-seed1-run.json";
  REQUIRE(fs::exists(json));
  CHECK(json_text(json, "finished") == "false");
  CHECK(json_text(json, "episodes_done") == "6");
  const double before = std::stod(json_text(json, "train_seconds"));
  CHECK(before > 0.0);
  const Outcome resumed = run_cli(command + " --resume --out cut", dir);
  CAPTURE(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(json_text(json, "finished") == "true");
  CHECK(std::stod(json_text(json, "train_seconds")) > before);
}

TEST_CASE("wall-clock SIGKILLs from outside, then --resume: byte-identical") {
  // The case guarded: train --agent small ... --checkpoint-every 20,
  // killed at ~0.7 s and ~1.5 s (episodes ~90 and ~135, before the first
  // architecture update at 200), must still resume.
  const std::string dir = fast_scratch_dir("crash_clock");
  const std::string command =
      "train --agent small --seed 1 --episodes 300 --checkpoint-every 20 --set env.horizon=60 "
      "--set dqn.replay_capacity=2000";
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(run_cli(command + " --out ref", dir, frozen_env()).exit_code == 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const DirSnapshot want = snapshot(dir + "/ref");
  int cut = 0;
  for (double fraction : {0.2, 0.45, 0.7}) {
    const std::string out = "at" + std::to_string(static_cast<int>(fraction * 100));
    const std::string cmd = "cd '" + dir + "' && NASDQN_TEST_FROZEN_MEASUREMENTS=1 exec '" +
                            std::string(NASDQN_APP_BINARY) + "' " + command + " --out " + out +
                            " >/dev/null 2>&1 </dev/null";
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds * fraction));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) ++cut;
    const Outcome resumed = run_cli(command + " --resume --out " + out, dir, frozen_env());
    CAPTURE(fraction);
    CAPTURE(resumed.err);
    CHECK(resumed.exit_code == 0);
    CHECK(first_difference(want, snapshot(dir + "/" + out)) == "");
    CHECK(leftover_temps(dir + "/" + out).empty());
  }
  // The timing is the machine's: a kill can land after the run finished.
  MESSAGE(cut << " of 3 wall-clock kills landed mid-run");
}
