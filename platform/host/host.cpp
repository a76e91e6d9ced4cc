#include "host.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace nasdqn_host {

bool measurements_frozen() {
  static const bool frozen = [] {
    const char* v = std::getenv("NASDQN_TEST_FROZEN_MEASUREMENTS");
    return v != nullptr && std::strcmp(v, "1") == 0;
  }();
  return frozen;
}

double monotonic_seconds() {
  if (measurements_frozen()) return 0.0;
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

void sleep_milliseconds(unsigned ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

bool read_stdin_line(std::string* line) {
  line->clear();
  int c = 0;
  bool any = false;
  while ((c = std::fgetc(stdin)) != EOF) {
    any = true;
    if (c == '\n') break;
    line->push_back(static_cast<char>(c));
  }
  if (!any) return false;
  if (!line->empty() && line->back() == '\r') line->pop_back();
  return true;
}

void ignore_broken_pipe() { ::signal(SIGPIPE, SIG_IGN); }

bool write_stdout_line(const std::string& line) {
  return std::fputs(line.c_str(), stdout) >= 0 && std::fputc('\n', stdout) != EOF && std::fflush(stdout) == 0;
}

bool get_env(const char* name, std::string* value) {
  const char* text = std::getenv(name);
  if (text == nullptr) return false;
  *value = text;
  return true;
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }
}  // namespace

void install_stop_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  // Past a file-size limit (ulimit -f, a batch system's quota) write(2)
  // then fails with EFBIG, which the writers report and clean up after,
  // instead of the process dying mid-write with a temporary left behind.
  ::signal(SIGXFSZ, SIG_IGN);
}

bool stop_requested() { return g_stop.load(); }
void request_stop() { g_stop.store(true); }
void raise_interrupt() { std::raise(SIGINT); }

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

double peak_rss_mib() {
  if (measurements_frozen()) return 0.0;
  struct rusage ru;
  if (::getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux reports KiB
}

double current_private_rss_mib() {
  // "Anonymous:" of /proc/self/smaps_rollup (kB): counted by walking the
  // page tables, so exact. statm's counters are not (per-thread caches,
  // approximate per-CPU sums on newer kernels), which is fine for a figure
  // but not for a test that asserts no page of growth.
  if (measurements_frozen()) return 0.0;
  const int fd = ::open("/proc/self/smaps_rollup", O_RDONLY);
  if (fd < 0) return 0.0;
  char text[4096];
  std::size_t used = 0;
  while (used < sizeof text - 1) {
    const ssize_t n = ::read(fd, text + used, sizeof text - 1 - used);
    if (n <= 0) break;
    used += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text[used] = '\0';
  const char* line = std::strstr(text, "\nAnonymous:");
  unsigned long kib = 0;
  if (line == nullptr || std::sscanf(line + 1, "Anonymous: %lu kB", &kib) != 1) return 0.0;
  return static_cast<double>(kib) / 1024.0;
}

unsigned hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1u : n;
}

}  // namespace nasdqn_host
