// The run-directory readers as a fuzz target, shared by the libFuzzer
// binary (fuzz_run_dir.cpp) and the regression runner (replay_inputs.cpp).
// Only text parsers and report code: no file is read or written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace nasdqn_fuzz {

// One input holds the four files of a run directory, split at the first
// three separators (ASCII record separator, which no run file contains):
//   nas-fp-seed1.csv RS nas-fp-seed1-decisions.csv RS nas-fp-seed1-run.json RS config.json
// A part that is not there (fewer separators) is a file that does not
// exist; config.json runs to the end of the input.
constexpr char kRunDirSeparator = '\x1e';

// Parses the files with the report's own parsers, checks what the parsers
// promise (a prefix of well-formed rows), then feeds the run (as two seeds
// of one agent and one of a fixed agent) through everything the report
// computes and writes into strings: metrics, summaries, claims, the CSV,
// Markdown and JSON summaries (which must parse as JSON), the figures, the
// HTML page and the per-run switch lines. Aborts when a promise is broken.
void run_dir_one(const std::uint8_t* data, std::size_t size);

// Seeds from the fixture run directory (a real run's files, see
// tests/app/data/run-dir): the whole run, each file alone, and torn
// copies. False when a fixture is missing or does not read cleanly.
bool write_run_dir_seeds(const std::string& out_dir, const std::string& fixture_dir, int* count);

}  // namespace nasdqn_fuzz
