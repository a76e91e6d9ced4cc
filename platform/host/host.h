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

// Seconds from an arbitrary origin, monotonic. Under the test hook
// NASDQN_TEST_FROZEN_MEASUREMENTS=1 the clock reads 0 and the memory
// figures below read 0, so that the wall-time columns of a run's files
// are as reproducible as the rest (the crash tests compare whole files).
double monotonic_seconds();

// Suspends the calling thread for at least `ms` milliseconds.
void sleep_milliseconds(unsigned ms);

// ---- Files -----------------------------------------------------------
// Every open, read, write, fsync, rename, link, unlink, close, mkdir,
// opendir and readdir below passes through a test-only fault hook (NASDQN_TEST_IO_FAULT, see
// io_faults.h): any of them can be made to fail with ENOSPC or EIO, or to
// kill the process, at its N-th call. Error texts name the operation, the
// file and the reason: "write failed on D/runs/x.csv: No space left on
// device".

// Creates `path` and its parents (each new directory's entry is synced);
// false with *error on failure.
bool make_dirs(const std::string& path, std::string* error);
bool path_exists(const std::string& path);
bool is_writable_dir(const std::string& path);

// Whole-file read. kMissing: the file does not exist; kFailed: it exists
// but could not be read (*error, when not null, says why in both cases).
enum class ReadResult { kRead, kMissing, kFailed };
ReadResult read_file(const std::string& path, std::string* out, std::string* error);
// True only when the file was read.
bool read_file(const std::string& path, std::string* out);

// Writes `path` atomically and durably: a temporary beside it (named
// "<path>.tmp.<host>.<pid>.<serial>", unique to this process and write),
// fsync, rename, fsync of the directory. A crash at any point leaves the
// old file or the new one; a power cut after it returns keeps the new one.
// On success, stale temporaries of `path` are removed (remove_stale_temps).
bool write_file_atomic(const std::string& path, const std::string& data, std::string* error);
bool write_file_atomic(const std::string& path, const void* data, std::size_t size, std::string* error);

// Creates `path` with `data` only if it does not exist yet, atomically
// (a synced temporary hard-linked into place): of many processes creating
// one file at once exactly one succeeds and every reader sees a whole
// file. kExisted: someone else's file is there (compare it yourself).
enum class CreateResult { kCreated, kExisted, kFailed };
CreateResult create_file_once(const std::string& path, const std::string& data, std::string* error);

// Removes the temporaries write_file_atomic left for `path` when a process
// died mid-write: this process's own, and those of processes of this host
// that no longer exist. Another host's (a cluster node sharing the
// directory) are left alone. Best effort: failures are ignored.
void remove_stale_temps(const std::string& path);

// fsync of a directory, so that entries created or renamed in it survive a
// power cut. File systems that cannot sync a directory (EINVAL) pass.
bool sync_dir(const std::string& dir, std::string* error);

// The names (not paths) of the regular files in `dir`, symlinks followed,
// in the directory's own order; entries that cannot be examined (a broken
// link) are skipped. False with *error "cannot list DIR: reason" when the
// directory cannot be opened or read.
bool list_files(const std::string& dir, std::vector<std::string>* names, std::string* error);

// A file written front to back: the run loop's CSVs, one row at a time.
// write() and print() collect text in memory; flush() hands it to the OS
// in one write(2), so a flushed row survives the process (not the
// machine); sync() flushes and fsyncs, after which it survives a power cut
// too. Not atomic: readers see a growing file, and a crash mid-flush can
// leave a torn last row. Every call returns false on failure, with a
// reason in *error when error is not null; after a failed flush the
// unwritten text is dropped (the caller stops).
class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };

  OutputFile() = default;
  ~OutputFile();  // flushes and closes; call close() to see its error
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Creates `path` or, with kTruncate, empties it; kAppend keeps what is there.
  bool open(const std::string& path, Mode mode, std::string* error);
  bool is_open() const { return fd_ >= 0; }
  bool write(const std::string& text, std::string* error);
  // printf-style formatting into the pending text.
  bool print(std::string* error, const char* format, ...) __attribute__((format(printf, 3, 4)));
  bool flush(std::string* error);
  bool sync(std::string* error);
  bool close(std::string* error);

 private:
  int fd_ = -1;
  std::string path_;
  std::string buffer_;    // written, not yet flushed
  std::size_t size_ = 0;  // bytes in the file after the last flush
};

// An exclusive lock on a lock file (flock(2)), held until release() or
// destruction, and dropped by the kernel when the holder dies however it
// dies: a killed run never leaves a lock behind. kBusy: another open file
// holds it; *holder is what that holder wrote in it ("pid 123 on node7").
// Works across processes of one machine; on NFS, Linux maps flock to the
// server's byte-range locks.
class FileLock {
 public:
  enum class Result { kLocked, kBusy, kFailed };

  FileLock() = default;
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  Result acquire(const std::string& path, std::string* holder, std::string* error);
  void release();
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// The value of the environment variable `name`; false when it is unset.
bool get_env(const char* name, std::string* value);

// SIGINT/SIGTERM set a flag instead of killing the process; SIGXFSZ is
// ignored, so that exceeding a file-size limit is a write error (EFBIG).
void install_stop_handlers();
bool stop_requested();
void request_stop();  // for tests and for errors in worker threads
// Sends this process SIGINT: the same path as Ctrl-C or `kill -INT`.
void raise_interrupt();

bool stderr_is_terminal();

// The next line of standard input, without its end of line (a '\r' before
// it is dropped too); false at the end of input or on a read error.
bool read_stdin_line(std::string* line);

// A write to a pipe whose reader has gone fails (write_stdout_line returns
// false) instead of killing the process with SIGPIPE: a plant that exits
// leaves the trainer to checkpoint and stop.
void ignore_broken_pipe();

// `line` and an end of line to standard output, flushed at once: the other
// end of a pipe waits for each answer.
bool write_stdout_line(const std::string& line);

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
