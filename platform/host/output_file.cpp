// OutputFile: rows collected in memory and handed to write(2) on flush(),
// so that each flush is one hooked write call and a row is never split
// across two of them by a library buffer.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "host.h"
#include "io_faults.h"

namespace nasdqn_host {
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
  buffer_.clear();
  const int flags = O_WRONLY | O_CREAT | (mode == Mode::kAppend ? O_APPEND : O_TRUNC);
  fd_ = detail::hooked_open(path, flags);
  if (fd_ < 0) return set_error(error, "cannot open " + path);
  // What is already there was written atomically (a resumed run's CSV is
  // rewritten through write_file_atomic) and so is on disk.
  struct stat st;
  size_ = ::fstat(fd_, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
  detail::track_output(this, fd_, size_);
  return true;
}

bool OutputFile::write(const std::string& text, std::string* error) {
  if (fd_ < 0) {
    errno = EBADF;
    return set_error(error, "cannot write " + path_);
  }
  buffer_ += text;
  return true;
}

bool OutputFile::print(std::string* error, const char* format, ...) {
  if (fd_ < 0) {
    errno = EBADF;
    return set_error(error, "cannot write " + path_);
  }
  char local[512];
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(local, sizeof local, format, args);
  va_end(args);
  if (n < 0) {
    va_end(again);
    errno = EINVAL;
    return set_error(error, "cannot format a line for " + path_);
  }
  if (static_cast<std::size_t>(n) < sizeof local) {
    buffer_.append(local, static_cast<std::size_t>(n));
  } else {
    const std::size_t at = buffer_.size();
    buffer_.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(&buffer_[at], static_cast<std::size_t>(n) + 1, format, again);
    buffer_.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
  return true;
}

bool OutputFile::flush(std::string* error) {
  if (fd_ < 0) {
    errno = EBADF;
    return set_error(error, "cannot flush " + path_);
  }
  if (buffer_.empty()) return true;
  const bool ok = detail::io_write_all(fd_, buffer_.data(), buffer_.size(), path_);
  // Dropped either way: after a failed write the run stops, and writing
  // the same bytes again later would duplicate the part that did land.
  if (ok) size_ += buffer_.size();
  buffer_.clear();
  return ok || set_error(error, "write failed on " + path_);
}

bool OutputFile::sync(std::string* error) {
  if (!flush(error)) return false;
  if (!detail::hooked_fsync(fd_, path_)) return set_error(error, "fsync failed on " + path_);
  detail::track_output(this, fd_, size_);
  return true;
}

bool OutputFile::close(std::string* error) {
  if (fd_ < 0) return true;
  const bool flushed = flush(error);
  detail::untrack_output(this);
  const int fd = fd_;
  fd_ = -1;
  if (!detail::hooked_close(fd, path_)) return flushed && set_error(error, "close failed on " + path_);
  return flushed;
}

}  // namespace nasdqn_host
