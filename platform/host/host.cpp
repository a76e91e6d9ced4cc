#include "host.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace nasdqn_host {

double monotonic_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

void sleep_milliseconds(unsigned ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

bool path_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

bool make_dirs(const std::string& path, std::string* error) {
  if (path.empty()) {
    *error = "empty directory name";
    return false;
  }
  std::string partial;
  for (std::size_t k = 0; k <= path.size(); ++k) {
    if (k == path.size() || path[k] == '/') {
      if (!partial.empty() && !path_exists(partial)) {
        if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
          *error = "cannot create directory " + partial + ": " + std::strerror(errno);
          return false;
        }
      }
    }
    if (k < path.size()) partial += path[k];
  }
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    *error = path + " is not a directory";
    return false;
  }
  return true;
}

bool is_writable_dir(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && ::access(path.c_str(), W_OK) == 0;
}

bool read_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

bool write_file_atomic(const std::string& path, const std::string& data, std::string* error) {
  return write_file_atomic(path, data.data(), data.size(), error);
}

bool write_file_atomic(const std::string& path, const void* bytes, std::size_t size, std::string* error) {
  const char* data = static_cast<const char*>(bytes);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    *error = "cannot write " + tmp + ": " + std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      *error = "write failed on " + tmp + ": " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    *error = "fsync/close failed on " + tmp + ": " + std::strerror(errno);
    return false;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno);
    return false;
  }
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const int dfd = ::open(dir.c_str(), O_RDONLY);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
  return true;
}

bool list_files(const std::string& dir, std::vector<std::string>* names, std::string* error) {
  names->clear();
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) {
    *error = "cannot list " + dir + ": " + std::strerror(errno);
    return false;
  }
  const std::string prefix = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  while (true) {
    errno = 0;
    const dirent* e = ::readdir(d);
    if (e == nullptr) break;
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st;
    if (::stat((prefix + name).c_str(), &st) == 0 && S_ISREG(st.st_mode)) names->push_back(name);
  }
  const int read_errno = errno;
  ::closedir(d);
  if (read_errno != 0) {
    *error = "cannot list " + dir + ": " + std::strerror(read_errno);
    return false;
  }
  return true;
}

namespace {
bool set_error(std::string* error, const std::string& what) {
  if (error != nullptr) *error = what + ": " + std::strerror(errno);
  return false;
}
}  // namespace

OutputFile::~OutputFile() { close(nullptr); }

bool OutputFile::open(const std::string& path, Mode mode, std::string* error) {
  close(nullptr);
  path_ = path;
  file_ = std::fopen(path.c_str(), mode == Mode::kAppend ? "a" : "w");
  return file_ != nullptr || set_error(error, "cannot open " + path);
}

bool OutputFile::write(const std::string& text, std::string* error) {
  if (file_ == nullptr) {
    errno = EBADF;
    return set_error(error, "cannot write " + path_);
  }
  return std::fwrite(text.data(), 1, text.size(), file_) == text.size() || set_error(error, "write failed on " + path_);
}

bool OutputFile::print(std::string* error, const char* format, ...) {
  if (file_ == nullptr) {
    errno = EBADF;
    return set_error(error, "cannot write " + path_);
  }
  va_list args;
  va_start(args, format);
  const int n = std::vfprintf(file_, format, args);
  va_end(args);
  return n >= 0 || set_error(error, "write failed on " + path_);
}

bool OutputFile::flush(std::string* error) {
  if (file_ == nullptr) {
    errno = EBADF;
    return set_error(error, "cannot flush " + path_);
  }
  return std::fflush(file_) == 0 || set_error(error, "write failed on " + path_);
}

bool OutputFile::close(std::string* error) {
  if (file_ == nullptr) return true;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  return rc == 0 || set_error(error, "close failed on " + path_);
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
}

bool stop_requested() { return g_stop.load(); }
void request_stop() { g_stop.store(true); }
void raise_interrupt() { std::raise(SIGINT); }

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

double peak_rss_mib() {
  struct rusage ru;
  if (::getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux reports KiB
}

double current_private_rss_mib() {
  // "Anonymous:" of /proc/self/smaps_rollup (kB): counted by walking the
  // page tables, so exact. statm's counters are not (per-thread caches,
  // approximate per-CPU sums on newer kernels), which is fine for a figure
  // but not for a test that asserts no page of growth.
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
