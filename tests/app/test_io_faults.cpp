// An injected ENOSPC or EIO at any file call of a short
// run (NASDQN_TEST_IO_FAULT=enospc@N / eio@N, every N the run makes) either
//   - stops it with one line that names the operation, the file and the
//     error, a non-zero exit, and a state that `--resume` (fault cleared)
//     finishes into files byte-identical to an uninterrupted run's; or
//   - changes nothing, when the call was a best-effort one (removing a
//     stale temporary, closing a file that was fully read): then the run
//     succeeds with the uninterrupted run's files.
// No temporary survives the successful end.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "crash_harness.h"

namespace fs = std::filesystem;
using namespace nasdqn_app_test;

namespace {

// The operations' wording in platform/host's error texts.
bool names_an_operation(const std::string& line) {
  for (const char* op : {"cannot create", "write failed on", "fsync failed on", "cannot rename", "cannot open",
                         "cannot read", "read failed on", "close failed on", "cannot list", "cannot write lock file",
                         "cannot lock"}) {
    if (contains(line, op)) return true;
  }
  return false;
}

// Every call, or every k-th (NASDQN_FAULT_SWEEP_STRIDE, set by CMake for
// slow builds) from a start that differs per sweep.
unsigned long sweep_stride() {
  const char* v = std::getenv("NASDQN_FAULT_SWEEP_STRIDE");
  const unsigned long k = v == nullptr ? 1ul : std::strtoul(v, nullptr, 10);
  return k == 0 ? 1ul : k;
}

// The first "nasdqn ..." line: progress lines ("finished nas seed 1: ...")
// of runs that completed before the fault may come first.
std::string first_line(const std::string& text) {
  std::size_t at = 0;
  while (at < text.size() && text.compare(at, 7, "nasdqn ") != 0) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) return "";
    at = nl + 1;
  }
  return text.substr(at, text.find('\n', at) - at);
}

struct SweepCounts {
  unsigned stopped = 0;
  unsigned harmless = 0;
  std::vector<unsigned long> harmless_calls;  // their N
};

// The calls whose failure may pass unnoticed: the stale-temporary clean-up
// (listing a directory, unlinking) and closing a file that was read in
// full. A write, fsync, rename, link, mkdir or open that failed silently
// would be a bug.
void check_harmless_are_best_effort(const SweepCounts& counts, const std::vector<TracedCall>& calls) {
  for (unsigned long n : counts.harmless_calls) {
    REQUIRE(n >= 1);
    REQUIRE(n <= calls.size());
    const TracedCall& c = calls[n - 1];
    CAPTURE(n);
    CAPTURE(c.op);
    CAPTURE(c.path);
    CHECK((c.op == "opendir" || c.op == "readdir" || c.op == "unlink" || c.op == "close"));
  }
}

// Runs `command --out D` with `fault`, then checks one of the two outcomes
// above; `resume` (with --out D appended) continues a stopped run.
void fault_and_resume(const std::string& dir, const std::string& command, const std::string& resume,
                      const std::string& fault, const char* reason, const DirSnapshot& want, SweepCounts* counts,
                      const std::string& prepare_from = "") {
  std::string out = fault;
  for (char& c : out) {
    if (c == '@' || c == '+') c = '_';
  }
  CAPTURE(fault);
  if (!prepare_from.empty()) fs::copy(dir + "/" + prepare_from, dir + "/" + out, fs::copy_options::recursive);
  const Outcome o = run_cli(command + " --out " + out, dir, frozen_env("NASDQN_TEST_IO_FAULT=" + fault));
  CAPTURE(o.err);
  if (o.exit_code == 0) {
    ++counts->harmless;
    counts->harmless_calls.push_back(std::stoul(fault.substr(fault.find('@') + 1)));
  } else {
    ++counts->stopped;
    CHECK((o.exit_code == 1 || o.exit_code == 2));
    const std::string line = first_line(o.err);
    CHECK(!line.empty());
    CHECK(names_an_operation(line));
    CHECK(contains(line, reason));
  }
  // A stopped run resumes; a harmless fault already gave the full result.
  check_result_and_clean(dir, out, o.exit_code == 0 ? std::string() : resume, want);
}

}  // namespace

TEST_CASE("ENOSPC and EIO at every file call of `nasdqn train`") {
  const std::string dir = fast_scratch_dir("io_faults");
  const std::string command = std::string("train --agent nas --seed 1 ") + crash_run_options();
  const Outcome ref = run_cli(command + " --out ref", dir, frozen_env("NASDQN_TEST_IO_FAULT=trace"));
  REQUIRE(ref.exit_code == 0);
  const std::vector<TracedCall> calls = traced_calls(ref);
  const unsigned long total = file_calls(ref);
  REQUIRE(calls.size() == total);
  const DirSnapshot want = snapshot(dir + "/ref");
  for (const std::string kind : {"enospc", "eio"}) {
    const char* reason = kind == "enospc" ? std::strerror(ENOSPC) : std::strerror(EIO);
    SweepCounts counts;
    const unsigned long stride = sweep_stride();
    unsigned tried = 0;
    for (unsigned long n = 1 + (kind == "eio" ? stride / 2 : 0); n <= total; n += stride, ++tried) {
      fault_and_resume(dir, command, command + " --resume", kind + "@" + std::to_string(n), reason, want, &counts);
    }
    MESSAGE(kind << " at " << tried << " of " << total << " calls: " << counts.stopped << " stopped the run, "
                 << counts.harmless << " hit a best-effort call");
    CHECK(counts.stopped + counts.harmless == tried);
    check_harmless_are_best_effort(counts, calls);
  }
}

TEST_CASE("a disk that stays full: every call from the N-th on fails") {
  const std::string dir = fast_scratch_dir("io_faults_sticky");
  const std::string command = std::string("train --agent nas --seed 1 ") + crash_run_options();
  const Outcome ref = run_cli(command + " --out ref", dir, frozen_env("NASDQN_TEST_IO_FAULT=count"));
  REQUIRE(ref.exit_code == 0);
  const unsigned long total = file_calls(ref);
  const DirSnapshot want = snapshot(dir + "/ref");
  SweepCounts counts;
  for (unsigned long n = 1; n <= total; n += total / 12) {
    fault_and_resume(dir, command, command + " --resume", "enospc@" + std::to_string(n) + "+", std::strerror(ENOSPC),
                     want, &counts);
  }
  // Only a fault that starts among the last, best-effort, calls can pass.
  CHECK(counts.stopped >= 11);
}

TEST_CASE("ENOSPC and EIO at every file call of a resume") {
  // A run killed half-way, then resumed under a fault at each of the
  // resume's own calls: reading the checkpoint, the CSVs and run.json,
  // truncating the CSVs, appending.
  const std::string dir = fast_scratch_dir("io_faults_resume");
  const std::string command = std::string("train --agent nas --seed 1 ") + crash_run_options();
  const Outcome ref = run_cli(command + " --out ref", dir, frozen_env("NASDQN_TEST_IO_FAULT=count"));
  REQUIRE(ref.exit_code == 0);
  const DirSnapshot want = snapshot(dir + "/ref");
  const unsigned long half = file_calls(ref) / 2;
  REQUIRE(run_cli(command + " --out killed", dir, frozen_env("NASDQN_TEST_IO_FAULT=kill@" + std::to_string(half)))
              .exit_code == kKilledStatus);
  fs::copy(dir + "/killed", dir + "/count", fs::copy_options::recursive);
  const Outcome counted = run_cli(command + " --resume --out count", dir, frozen_env("NASDQN_TEST_IO_FAULT=trace"));
  REQUIRE(counted.exit_code == 0);
  REQUIRE(first_difference(want, snapshot(dir + "/count")) == "");
  const std::vector<TracedCall> calls = traced_calls(counted);
  const unsigned long total = calls.size();
  for (const std::string kind : {"enospc", "eio"}) {
    const char* reason = kind == "enospc" ? std::strerror(ENOSPC) : std::strerror(EIO);
    SweepCounts counts;
    const unsigned long stride = sweep_stride();
    for (unsigned long n = 1 + (kind == "eio" ? 0 : stride / 2); n <= total; n += stride) {
      fault_and_resume(dir, command + " --resume", command + " --resume", kind + "@" + std::to_string(n), reason,
                       want, &counts, "killed");
    }
    MESSAGE(kind << " at each of the resume's " << total << " calls: " << counts.stopped << " stopped, "
                 << counts.harmless << " best-effort");
    check_harmless_are_best_effort(counts, calls);
  }
}

TEST_CASE("a real file-size limit (ulimit -f) mid-checkpoint: a clean error, no temporary, exact resume") {
  // Not injected: the kernel refuses the write past the limit (EFBIG; the
  // app ignores SIGXFSZ, which would otherwise kill it mid-write and leave
  // the temporary behind).
  const std::string dir = fast_scratch_dir("io_fsize");
  const std::string command = std::string("train --agent nas --seed 1 ") + crash_run_options();
  REQUIRE(run_cli(command + " --out ref", dir, frozen_env()).exit_code == 0);
  const DirSnapshot want = snapshot(dir + "/ref");
  std::size_t biggest = 0;
  for (const auto& kv : want) biggest = std::max(biggest, kv.second.size());
  // A limit above config.json and the first checkpoint, below the later
  // ones (10 blocks: 5 KiB in dash, /bin/sh here; 10 KiB in bash).
  REQUIRE(biggest > 5 * 1024);
  const Outcome o = run_cli(command + " --out cut", dir, "ulimit -f 10 &&" + std::string(" ") + frozen_env());
  CAPTURE(o.err);
  CHECK(o.exit_code == 1);
  CHECK(contains(first_line(o.err), "write failed on cut/checkpoints/nas-seed1.ckpt.tmp."));
  CHECK(fs::exists(dir + "/cut/checkpoints/nas-seed1.ckpt"));  // the last good one
  CHECK(contains(first_line(o.err), std::strerror(EFBIG)));
  CHECK(leftover_temps(dir + "/cut").empty());
  const Outcome resumed = run_cli(command + " --resume --out cut", dir, frozen_env());
  CHECK(resumed.exit_code == 0);
  CHECK(first_difference(want, snapshot(dir + "/cut")) == "");
}
