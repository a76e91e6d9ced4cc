// FileLock: flock(2) on a lock file, so that the kernel drops the lock the
// moment its holder dies, however it dies; a killed run never leaves a
// lock to be removed by hand.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "host.h"
#include "io_faults.h"

namespace nasdqn_host {

FileLock::~FileLock() { release(); }

FileLock::FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FileLock::Result FileLock::acquire(const std::string& path, std::string* holder, std::string* error) {
  release();
  const int fd = detail::hooked_open(path, O_RDWR | O_CREAT);
  if (fd < 0) {
    *error = "cannot open lock file " + path + ": " + std::strerror(errno);
    return Result::kFailed;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    if (why == EWOULDBLOCK) {
      // Who holds it, as the holder wrote it (best effort: it may be
      // between its lock and its write).
      char buf[128] = {0};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("another process");
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      *holder = text;
      ::close(fd);
      return Result::kBusy;
    }
    *error = "cannot lock " + path + ": " + std::strerror(why);
    ::close(fd);
    return Result::kFailed;
  }
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "?");
  const std::string me = "pid " + std::to_string(::getpid()) + " on " + host + "\n";
  if (::ftruncate(fd, 0) != 0 || !detail::io_write_all(fd, me.data(), me.size(), path)) {
    *error = "cannot write lock file " + path + ": " + std::strerror(errno);
    ::close(fd);
    return Result::kFailed;
  }
  fd_ = fd;
  return Result::kLocked;
}

void FileLock::release() {
  if (fd_ < 0) return;
  // Closing drops the lock; the file stays (removing it would race with a
  // process that has it open and is about to lock it).
  ::close(fd_);
  fd_ = -1;
}

}  // namespace nasdqn_host
