// The test-only fault hook behind every file call platform/host makes.
//
// NASDQN_TEST_IO_FAULT, read once at the first file call, says what to do:
//   count        count the calls; at exit print "nasdqn host: N file calls"
//                to stderr (how a test learns the range of N to sweep)
//   trace        count, and print every call as "nasdqn io N OP BYTES PATH"
//                to stderr (how a test finds the N of one particular call)
//   enospc@N     the N-th call (1-based) fails with ENOSPC; later calls work
//   eio@N        the same with EIO
//   enospc@N+    every call from the N-th on fails (a disk that stays full)
//   eio@N+       the same with EIO
//   kill@N       the process SIGKILLs itself at the N-th call; when that call
//                is a write of more than one byte, half of it is written
//                first (a torn write: half a CSV row, half a checkpoint)
//   powercut@N   like kill@N, but first every file written through
//                OutputFile loses what was not fsynced: what a power cut
//                does to the page cache (renames and directory entries are
//                not rolled back; see apps/README.md, "What survives what")
// Unset or empty: no hook, no counting cost beyond one relaxed atomic add.
// A malformed value stops the program at its first file call with a
// message, so that a typo cannot turn a fault test into a plain run.
#pragma once

#include <cstddef>
#include <string>

namespace nasdqn_host {
namespace detail {

enum class IoOp { kOpen, kRead, kWrite, kFsync, kRename, kLink, kUnlink, kClose, kMkdir, kOpenDir, kReadDir };

// Called before each file call. Returns 0 to go ahead, or the errno the
// call must fail with (errno is also set). Never returns for kill/powercut.
// `path` and `bytes` (writes) are for the trace.
int io_fault(IoOp op, const std::string& path, std::size_t bytes = 0);

// The file calls themselves, each through io_fault first; they return
// what the system call does (-1 / false with errno set on failure).
int hooked_open(const std::string& path, int flags, unsigned mode = 0644);
bool hooked_close(int fd, const std::string& path);  // the descriptor is released even on failure
bool hooked_fsync(int fd, const std::string& path);
bool hooked_unlink(const std::string& path);

// write(2) of all `size` bytes to `fd`, through the hook: each write(2) is
// one call. Returns false with errno set on failure.
bool io_write_all(int fd, const void* data, std::size_t size, const std::string& path);

// OutputFile's files, for the power-cut model: what each has synced.
void track_output(const void* owner, int fd, std::size_t synced_size);
void untrack_output(const void* owner);

}  // namespace detail
}  // namespace nasdqn_host
