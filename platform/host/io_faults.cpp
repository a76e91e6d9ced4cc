#include "io_faults.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

namespace nasdqn_host {
namespace detail {
namespace {

enum class Action { kNone, kCount, kTrace, kFail, kKill, kPowercut };

struct FaultPlan {
  Action action = Action::kNone;
  unsigned long long at = 0;  // the call number that triggers
  bool sticky = false;        // fail every call from `at` on
  int error = 0;              // errno for kFail
};

[[noreturn]] void die_now() {
  ::kill(::getpid(), SIGKILL);
  std::abort();  // not reached
}

std::atomic<unsigned long long> g_calls{0};

void print_count() {
  std::fprintf(stderr, "nasdqn host: %llu file calls\n", g_calls.load());
}

bool parse_plan(const char* text, FaultPlan* plan) {
  const std::string spec = text;
  if (spec.empty()) return true;
  if (spec == "count" || spec == "trace") {
    plan->action = spec == "count" ? Action::kCount : Action::kTrace;
    return true;
  }
  const std::size_t at = spec.find('@');
  if (at == std::string::npos) return false;
  const std::string what = spec.substr(0, at);
  std::string number = spec.substr(at + 1);
  if (!number.empty() && number.back() == '+') {
    plan->sticky = true;
    number.pop_back();
  }
  if (number.empty() || number.size() > 18 || number.find_first_not_of("0123456789") != std::string::npos) return false;
  plan->at = std::strtoull(number.c_str(), nullptr, 10);
  if (plan->at == 0) return false;
  if (what == "enospc" || what == "eio") {
    plan->action = Action::kFail;
    plan->error = what == "enospc" ? ENOSPC : EIO;
    return true;
  }
  if (plan->sticky) return false;
  if (what == "kill") plan->action = Action::kKill;
  else if (what == "powercut") plan->action = Action::kPowercut;
  else return false;
  return true;
}

const FaultPlan& plan() {
  static const FaultPlan p = [] {
    FaultPlan parsed;
    const char* text = std::getenv("NASDQN_TEST_IO_FAULT");
    if (text != nullptr && !parse_plan(text, &parsed)) {
      std::fprintf(stderr,
                   "nasdqn: NASDQN_TEST_IO_FAULT='%s' is not count, trace, enospc@N, eio@N, enospc@N+, eio@N+, "
                   "kill@N or powercut@N\n", text);
      std::exit(2);
    }
    if (parsed.action == Action::kCount || parsed.action == Action::kTrace) std::atexit(print_count);
    return parsed;
  }();
  return p;
}

// The power-cut model's view of the open OutputFiles.
struct Tracked {
  int fd;
  std::size_t synced;
};
std::mutex g_outputs_mu;
std::map<const void*, Tracked>& outputs() {
  static std::map<const void*, Tracked> m;
  return m;
}

[[noreturn]] void power_cut() {
  std::lock_guard<std::mutex> lock(g_outputs_mu);
  for (const auto& kv : outputs()) {
    if (::ftruncate(kv.second.fd, static_cast<off_t>(kv.second.synced)) != 0) {
      std::fprintf(stderr, "nasdqn host: power-cut model could not truncate fd %d\n", kv.second.fd);
    }
  }
  die_now();
}

const char* op_name(IoOp op) {
  switch (op) {
    case IoOp::kOpen: return "open";
    case IoOp::kRead: return "read";
    case IoOp::kWrite: return "write";
    case IoOp::kFsync: return "fsync";
    case IoOp::kRename: return "rename";
    case IoOp::kLink: return "link";
    case IoOp::kUnlink: return "unlink";
    case IoOp::kClose: return "close";
    case IoOp::kMkdir: return "mkdir";
    case IoOp::kOpenDir: return "opendir";
    case IoOp::kReadDir: return "readdir";
  }
  return "?";
}

}  // namespace

int io_fault(IoOp op, const std::string& path, std::size_t bytes) {
  const FaultPlan& p = plan();
  if (p.action == Action::kNone) return 0;
  const unsigned long long n = g_calls.fetch_add(1) + 1;
  if (p.action == Action::kTrace) {
    std::fprintf(stderr, "nasdqn io %llu %s %zu %s\n", n, op_name(op), bytes, path.c_str());
    return 0;
  }
  if (p.action == Action::kCount) return 0;
  if (n < p.at || (n > p.at && !p.sticky)) return 0;
  if (p.action == Action::kKill) die_now();
  if (p.action == Action::kPowercut) power_cut();
  errno = p.error;
  return p.error;
}

int hooked_open(const std::string& path, int flags, unsigned mode) {
  if (io_fault(IoOp::kOpen, path) != 0) return -1;
  int fd;
  do {
    fd = ::open(path.c_str(), flags | O_CLOEXEC, static_cast<mode_t>(mode));
  } while (fd < 0 && errno == EINTR);
  return fd;
}

bool hooked_close(int fd, const std::string& path) {
  if (io_fault(IoOp::kClose, path) != 0) {
    const int saved = errno;
    ::close(fd);  // released either way, as after a failing close(2)
    errno = saved;
    return false;
  }
  return ::close(fd) == 0;
}

bool hooked_fsync(int fd, const std::string& path) {
  if (io_fault(IoOp::kFsync, path) != 0) return false;
  return ::fsync(fd) == 0;
}

bool hooked_unlink(const std::string& path) {
  if (io_fault(IoOp::kUnlink, path) != 0) return false;
  return ::unlink(path.c_str()) == 0;
}

bool io_write_all(int fd, const void* data, std::size_t size, const std::string& path) {
  const char* bytes = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const FaultPlan& p = plan();
    const bool tear = (p.action == Action::kKill || p.action == Action::kPowercut) &&
                      g_calls.load() + 1 == p.at && size - done > 1;
    if (tear) {
      // Half of this write reaches the file, then the process dies: the
      // torn row or checkpoint a kill -9 can leave.
      const std::size_t half = (size - done) / 2;
      if (::write(fd, bytes + done, half) < 0) std::fprintf(stderr, "nasdqn host: torn write failed\n");
    }
    if (io_fault(IoOp::kWrite, path, size - done) != 0) return false;
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void track_output(const void* owner, int fd, std::size_t synced_size) {
  std::lock_guard<std::mutex> lock(g_outputs_mu);
  outputs()[owner] = Tracked{fd, synced_size};
}

void untrack_output(const void* owner) {
  std::lock_guard<std::mutex> lock(g_outputs_mu);
  outputs().erase(owner);
}

}  // namespace detail
}  // namespace nasdqn_host
