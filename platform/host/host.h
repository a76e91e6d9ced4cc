// Host platform seam: the only code that touches the clock, the file
// system, signals, the terminal and process statistics. lib/ never sees it.
#pragma once

#include <cstdint>
#include <cstddef>
#include <string>

namespace nasdqn_host {

// Seconds from an arbitrary origin, monotonic.
double monotonic_seconds();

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

// SIGINT/SIGTERM set a flag instead of killing the process.
void install_stop_handlers();
bool stop_requested();
void request_stop();  // for tests and for errors in worker threads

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
