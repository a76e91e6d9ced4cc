// Whole-file reads and atomic writes, directories, stale temporaries. Every
// open, read, write, fsync, rename, link, unlink, close, mkdir, opendir and
// readdir goes through the fault hook (io_faults.h) so that tests can fail or kill at
// any of them.
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "host.h"
#include "io_faults.h"

namespace nasdqn_host {

using detail::hooked_close;
using detail::hooked_fsync;
using detail::hooked_open;
using detail::hooked_unlink;
using detail::io_fault;
using detail::IoOp;

namespace {

std::string reason() { return std::strerror(errno); }

std::string dir_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

const std::string& host_name() {
  static const std::string name = [] {
    char buf[256] = {0};
    if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return std::string("host");
    std::string n = buf;
    for (char& c : n) {
      if (c == '/') c = '_';
    }
    return n;
  }();
  return name;
}

std::atomic<unsigned long> g_temp_serial{0};

// "<path>.tmp.<host>.<pid>.<serial>": unique per process and per write, so
// writers of one shared file (config.json) never share a temporary, and the
// owner of a leftover is known (see remove_stale_temps).
std::string temp_name(const std::string& path) {
  return path + ".tmp." + host_name() + "." + std::to_string(::getpid()) + "." +
         std::to_string(g_temp_serial.fetch_add(1));
}

// Writes `data` to a fresh temporary beside `path` and fsyncs it; the
// temporary's name in *tmp. On failure the temporary is removed (best
// effort) and *error names it, the operation and the reason.
bool write_synced_temp(const std::string& path, const char* data, std::size_t size, std::string* tmp,
                       std::string* error) {
  *tmp = temp_name(path);
  const int fd = hooked_open(*tmp, O_WRONLY | O_CREAT | O_EXCL);
  if (fd < 0) {
    *error = "cannot create " + *tmp + ": " + reason();
    return false;
  }
  std::string failed;
  if (!detail::io_write_all(fd, data, size, *tmp)) failed = "write failed on ";
  else if (!hooked_fsync(fd, *tmp)) failed = "fsync failed on ";
  if (!failed.empty()) {
    *error = failed + *tmp + ": " + reason();
    ::close(fd);
    hooked_unlink(*tmp);
    return false;
  }
  if (!hooked_close(fd, *tmp)) {
    *error = "close failed on " + *tmp + ": " + reason();
    hooked_unlink(*tmp);
    return false;
  }
  return true;
}

}  // namespace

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
        const bool made = io_fault(IoOp::kMkdir, partial) == 0 && ::mkdir(partial.c_str(), 0755) == 0;
        if (!made && errno != EEXIST) {
          *error = "cannot create directory " + partial + ": " + reason();
          return false;
        }
        // The new entry must survive a power cut with what goes into it.
        if (made && !sync_dir(dir_of(partial), error)) return false;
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

ReadResult read_file(const std::string& path, std::string* out, std::string* error) {
  out->clear();
  const int fd = hooked_open(path, O_RDONLY);
  if (fd < 0) {
    const bool missing = errno == ENOENT;
    if (error != nullptr) *error = "cannot read " + path + ": " + reason();
    return missing ? ReadResult::kMissing : ReadResult::kFailed;
  }
  char buf[1 << 16];
  while (true) {
    if (io_fault(IoOp::kRead, path) != 0) {
      if (error != nullptr) *error = "read failed on " + path + ": " + reason();
      ::close(fd);
      return ReadResult::kFailed;
    }
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      if (error != nullptr) *error = "read failed on " + path + ": " + reason();
      ::close(fd);
      return ReadResult::kFailed;
    }
    out->append(buf, static_cast<std::size_t>(n));
  }
  // Everything was read: a failing close of a read-only descriptor loses
  // nothing, so it is not an error.
  hooked_close(fd, path);
  return ReadResult::kRead;
}

bool read_file(const std::string& path, std::string* out) { return read_file(path, out, nullptr) == ReadResult::kRead; }

bool sync_dir(const std::string& dir, std::string* error) {
  const int fd = hooked_open(dir, O_RDONLY | O_DIRECTORY);
  if (fd < 0) {
    *error = "cannot open directory " + dir + " to sync it: " + reason();
    return false;
  }
  // EINVAL: a file system that cannot sync directories (some network and
  // FUSE ones); there is nothing more to do there.
  if (!hooked_fsync(fd, dir) && errno != EINVAL) {
    *error = "fsync failed on directory " + dir + ": " + reason();
    ::close(fd);
    return false;
  }
  if (!hooked_close(fd, dir)) {
    *error = "close failed on directory " + dir + ": " + reason();
    return false;
  }
  return true;
}

bool write_file_atomic(const std::string& path, const std::string& data, std::string* error) {
  return write_file_atomic(path, data.data(), data.size(), error);
}

bool write_file_atomic(const std::string& path, const void* bytes, std::size_t size, std::string* error) {
  std::string tmp;
  if (!write_synced_temp(path, static_cast<const char*>(bytes), size, &tmp, error)) return false;
  if (io_fault(IoOp::kRename, path) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot rename " + tmp + " to " + path + ": " + reason();
    hooked_unlink(tmp);
    return false;
  }
  if (!sync_dir(dir_of(path), error)) return false;
  remove_stale_temps(path);
  return true;
}

CreateResult create_file_once(const std::string& path, const std::string& data, std::string* error) {
  std::string tmp;
  if (!write_synced_temp(path, data.data(), data.size(), &tmp, error)) return CreateResult::kFailed;
  // link(2) creates `path` only if it does not exist, atomically, and the
  // file it names is already complete: the first of many writers wins and
  // the others see the winner's whole file.
  const bool linked = io_fault(IoOp::kLink, path) == 0 && ::link(tmp.c_str(), path.c_str()) == 0;
  const int link_errno = errno;
  hooked_unlink(tmp);
  remove_stale_temps(path);
  if (!linked) {
    errno = link_errno;
    if (link_errno == EEXIST) return CreateResult::kExisted;
    *error = "cannot create " + path + ": " + reason();
    return CreateResult::kFailed;
  }
  if (!sync_dir(dir_of(path), error)) return CreateResult::kFailed;
  return CreateResult::kCreated;
}

void remove_stale_temps(const std::string& path) {
  const std::string dir = dir_of(path);
  const std::string prefix = base_of(path) + ".tmp." + host_name() + ".";
  std::vector<std::string> names;
  std::string ignored;
  if (!list_files(dir, &names, &ignored)) return;
  const long self = static_cast<long>(::getpid());
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    // <pid>.<serial> after the prefix.
    const std::string rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == std::string::npos || dot == 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() + dot || pid <= 0) continue;
    // This process's own leftovers (a failed earlier write of this path;
    // no write of one path runs twice at once in a process) and those of a
    // process of this host that no longer exists. Another host's pid says
    // nothing here, so those are left alone.
    const bool dead = pid != self && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    if (pid == self || dead) hooked_unlink(dir + "/" + name);
  }
}

bool list_files(const std::string& dir, std::vector<std::string>* names, std::string* error) {
  names->clear();
  DIR* d = io_fault(IoOp::kOpenDir, dir) == 0 ? ::opendir(dir.c_str()) : nullptr;
  if (d == nullptr) {
    *error = "cannot list " + dir + ": " + reason();
    return false;
  }
  const std::string prefix = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  // One hooked read for the whole listing: the number of calls a run makes
  // should not grow with the number of files beside its own.
  int read_errno = io_fault(IoOp::kReadDir, dir) != 0 ? errno : 0;
  while (read_errno == 0) {
    errno = 0;
    const dirent* e = ::readdir(d);
    if (e == nullptr) {
      read_errno = errno;
      break;
    }
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st;
    if (::stat((prefix + name).c_str(), &st) == 0 && S_ISREG(st.st_mode)) names->push_back(name);
  }
  ::closedir(d);
  if (read_errno != 0) {
    errno = read_errno;
    *error = "cannot list " + dir + ": " + reason();
    return false;
  }
  return true;
}

}  // namespace nasdqn_host
