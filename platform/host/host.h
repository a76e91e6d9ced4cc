// Host platform seam: the only code that touches the clock, the file
// system, the environment, signals, the terminal and process statistics.
// lib/ never sees it; apps/ reaches all of these through here and nowhere
// else, so a fault-injection hook has one place to go.
#pragma once

#include <cstdint>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace nasdqn_host {

// Seconds from an arbitrary origin, monotonic.
double monotonic_seconds();

// Suspends the calling thread for at least `ms` milliseconds.
void sleep_milliseconds(unsigned ms);

// Creates `path` and its parents; false with *error on failure.
bool make_dirs(const std::string& path, std::string* error);
bool path_exists(const std::string& path);
bool is_writable_dir(const std::string& path);

// Whole-file read; false when missing or unreadable.
bool read_file(const std::string& path, std::string* out);

// Writes `path` atomically: a temp file beside it, fsync, rename, fsync of
// the directory. A crash at any point leaves either the old or the new file.
bool write_file_atomic(const std::string& path, const std::string& data, std::string* error);
bool write_file_atomic(const std::string& path, const void* data, std::size_t size, std::string* error);

// The names (not paths) of the regular files in `dir`, symlinks followed,
// in the directory's own order; entries that cannot be examined (a broken
// link) are skipped. False with *error "cannot list DIR: reason" when the
// directory cannot be opened or read.
bool list_files(const std::string& dir, std::vector<std::string>* names, std::string* error);

// A file written front to back through stdio's buffer: the run loop's CSVs,
// one row at a time. Not atomic (readers see a growing file, a torn last
// row after a crash); flush() hands the buffer to the OS without fsync, so
// a flushed row survives the process, not the machine. Every call returns
// false on failure, with a reason in *error when error is not null.
class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };

  OutputFile() = default;
  ~OutputFile();  // closes; call close() to see its error
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Creates `path` or, with kTruncate, empties it; kAppend keeps what is there.
  bool open(const std::string& path, Mode mode, std::string* error);
  bool is_open() const { return file_ != nullptr; }
  bool write(const std::string& text, std::string* error);
  // printf-style formatting straight into the buffer.
  bool print(std::string* error, const char* format, ...) __attribute__((format(printf, 3, 4)));
  bool flush(std::string* error);
  bool close(std::string* error);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// The value of the environment variable `name`; false when it is unset.
bool get_env(const char* name, std::string* value);

// SIGINT/SIGTERM set a flag instead of killing the process.
void install_stop_handlers();
bool stop_requested();
void request_stop();  // for tests and for errors in worker threads
// Sends this process SIGINT: the same path as Ctrl-C or `kill -INT`.
void raise_interrupt();

bool stderr_is_terminal();

// Peak resident set size of this process, MiB.
double peak_rss_mib();
// The anonymous part of the current resident set, MiB, exactly (from
// /proc/self/smaps_rollup; 0 if unavailable): heap, stack, the trainer's
// storage, the memory a run owns.
// Code pages of the binary and its libraries, which become resident the
// first time a path runs, are left out.
double current_private_rss_mib();

unsigned hardware_threads();

}  // namespace nasdqn_host
