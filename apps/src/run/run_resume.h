// What lets a run stop and go on: its checkpoint
// (DIR/checkpoints/<stem>.ckpt: saved through one buffer sized per run,
// loaded with the library's checks), its lock, and the checks made before
// anything is written: whether the run's files exist already, and what
// resuming it would do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/host.h"
#include "nasdqn/trainer.h"
#include "run/run_one.h"

namespace nasdqn_app {

// The files a run would write; used to refuse overwriting without --force.
bool run_outputs_exist(const std::string& out_dir, const std::string& agent, std::uint64_t seed);

// DIR/checkpoints/<agent>-seed<K>.ckpt
std::string checkpoint_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed);

// DIR/checkpoints/<agent>-seed<K>.lock
std::string run_lock_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed);

// Takes the run's lock, held as long as *lock is: one process at a time
// writes a run's files. The kernel drops it when the holder dies, so a
// killed run never blocks its resume. false with *error ("nas-seed1 is
// being run by pid 123 on node7 (lock DIR/checkpoints/nas-seed1.lock)")
// while another process holds it. DIR/checkpoints must exist.
bool lock_run(const std::string& out_dir, const std::string& agent, std::uint64_t seed,
              nasdqn_host::FileLock* lock, std::string* error);

// What resuming a run would do, checked before anything is written.
enum class ResumeKind { kFinished, kFromCheckpoint, kFromStart };
// Validates the run's checkpoint (frame, CRC, configuration equal to the
// spec's) without writing anything. false with *error naming the file and
// the reason when the checkpoint is refused.
bool check_resumable(const RunSpec& spec, ResumeKind* kind, std::string* error);

// Loads the run's checkpoint into `t` (initialised with the spec's config).
bool load_checkpoint(const std::string& path, nasdqn::Trainer& t, std::string* error);

// Into `buffer`, sized once per run to the configuration's largest
// checkpoint (checkpoint_capacity): a checkpoint grows with the replay
// ring's fill, and a fresh allocation per save would leave the heap holding
// the largest one from whenever the ring first filled (measured: +1.4 MiB
// resident between episodes 200 and 300 of the default protocol).
bool save_checkpoint(const std::string& path, const nasdqn::Trainer& t, std::vector<std::uint8_t>* buffer,
                     std::string* error);

}  // namespace nasdqn_app
