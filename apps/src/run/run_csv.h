// The two CSVs of a run, DIR/runs/<stem>.csv and <stem>-decisions.csv
// (formats in common/run_files.h): the trainer sink that writes a row per
// episode and per architecture update (and, on the way, times the switches
// and feeds the live progress figures), and the steps around the files: a
// fresh file opened with its header, a resumed one cut back to the rows its
// checkpoint covers, the rows synced before a checkpoint may claim them.
#pragma once

#include <cstdint>
#include <string>

#include "host/host.h"
#include "nasdqn/trainer.h"
#include "run/run_one.h"

namespace nasdqn_app {

// Everything the sink callbacks need, with per-episode timing.
struct RunSink {
  const nasdqn::Trainer* trainer = nullptr;
  // The first failed row write, e.g. "write failed on D/runs/x.csv: No
  // space left on device"; the run loop stops at it before another
  // checkpoint can claim rows that never reached the file.
  std::string error;
  nasdqn_host::OutputFile* episodes = nullptr;
  nasdqn_host::OutputFile* decisions = nullptr;
  RunProgress* progress = nullptr;
  double episode_started = 0;
  double switch_started = 0;
  double switch_seconds = 0;
};

// The trainer sink over `rows` (which must outlive it).
nasdqn::TrainerSink csv_sink(RunSink* rows);

// A fresh CSV with its header already written through to the file: a run
// killed before its first decision row still leaves a well-formed file.
bool open_for_write(nasdqn_host::OutputFile* f, const std::string& path, const char* header, std::string* error);

// Keeps the header and the first `rows` data rows of a CSV, rewritten
// atomically: rows written after the checkpoint, and a torn last line, are
// dropped and recomputed. A checkpoint is written only after the rows it
// covers were synced, so fewer rows than it covers means the file was
// damaged afterwards; that is refused. With rows = 0 a missing or torn
// header (a run killed while creating its files) is simply written anew.
bool truncate_csv(const std::string& path, const char* header, std::uint32_t rows, std::string* error);

// Before a checkpoint: the rows it covers reach the disk first, so that
// after a power cut a checkpoint never covers rows the CSVs lost.
bool sync_rows(nasdqn_host::OutputFile* episodes, nasdqn_host::OutputFile* decisions, std::string* error);

}  // namespace nasdqn_app
