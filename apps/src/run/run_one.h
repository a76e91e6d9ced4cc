// One training run (one agent, one seed) from start to finish: the trainer,
// its storage, and the files it writes under DIR/runs/.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct PlantPipe;  // run/plant_pipe.h

struct RunSpec {
  std::string agent;           // nas, random, small, medium, large
  std::uint64_t seed = 1;
  nasdqn::TrainerConfig config;  // agent and seed already applied
  std::string out_dir;
  // Write DIR/checkpoints/<stem>.ckpt every this many episodes (0: only on
  // interruption). Checkpoints are written atomically.
  std::uint32_t checkpoint_every = 50;
  // Continue from the run's checkpoint (see check_resumable,
  // run/run_resume.h) instead of starting over; a finished run is skipped.
  bool resume = false;
  // The plant over standard input and output (`train --plant stdio`,
  // run/plant_pipe.h) instead of the built-in one; its final greedy
  // evaluation is over the pipe too.
  PlantPipe* pipe = nullptr;
};

// Live figures of a run, read by the progress display from another thread.
struct RunProgress {
  std::atomic<std::uint32_t> episodes_done{0};
  std::atomic<std::uint32_t> episodes_total{0};
  std::atomic<std::uint64_t> steps_done{0};
  std::atomic<std::uint32_t> arch_index{0};
  std::atomic<double> started_at{0.0};  // monotonic seconds; 0 = not started
  std::atomic<bool> finished{false};
  std::string label;                    // "nas seed 1", set before start
  nasdqn::SearchSpace space;            // to name arch_index
};

struct RunResult {
  bool ok = false;
  bool skipped = false;      // resume found the run already finished
  bool interrupted = false;  // stopped by SIGINT/SIGTERM
  // A pipe run: standard input ended before the run did (a clean stop,
  // like an interruption; a line that broke the protocol is the pipe's
  // own record, PlantPipe::bad_line). mid_episode: a stop came inside an
  // episode, so the last periodic checkpoint stands (an episode of a plant
  // outside the library cannot be resumed in its middle).
  bool end_of_input = false;
  bool mid_episode = false;
  // Stopped by divergence (ok stays true: the run did what it should, stop
  // at once): one line naming the run, the episode, what went non-finite
  // and the usual causes.
  bool diverged = false;
  std::string divergence_line;
  std::string error;
  double train_seconds = 0;
  double switch_seconds = 0;
  std::uint32_t switches = 0;
  std::uint32_t episodes_done = 0;
  // The process's private resident memory (MiB, anonymous: heap, stack,
  // storage; nasdqn_host::current_private_rss_mib) when episode
  // kRssEarlyEpisode ended (-1 if this
  // invocation did not run it, e.g. resumed past it) and when the training
  // loop ended. Process-wide: with --jobs > 1 other runs' memory is in
  // both; a single `train` measures one run.
  double rss_mib_early = -1;
  double rss_mib_end = -1;
};

// Where run.json's first private-memory sample is taken: from here to the
// end of the run (2000 episodes in the reference runs) the memory must not
// grow; run.json names it.
constexpr std::uint32_t kRssEarlyEpisode = 200;

// Runs `spec` to the end (or until a stop is requested), writing the
// episodes CSV, the decisions CSV and the run JSON (see run_files.h).
RunResult execute_run(const RunSpec& spec, RunProgress* progress);

}  // namespace nasdqn_app
