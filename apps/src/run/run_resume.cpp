// A run's checkpoint, lock and resume check (run_resume.h).
#include "run/run_resume.h"

#include <cstdint>
#include <string>
#include <vector>

#include "common/run_files.h"
#include "nasdqn/checkpoint.h"
#include "run/owned_trainer.h"
#include "run/run_json.h"

namespace nasdqn_app {

bool run_outputs_exist(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  const std::string stem = run_stem(agent, static_cast<unsigned>(seed));
  return nasdqn_host::path_exists(episodes_csv_path(out_dir, stem)) ||
         nasdqn_host::path_exists(decisions_csv_path(out_dir, stem)) ||
         nasdqn_host::path_exists(run_json_path(out_dir, stem)) ||
         nasdqn_host::path_exists(checkpoint_path(out_dir, agent, seed));
}

std::string checkpoint_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  return out_dir + "/checkpoints/" + run_stem(agent, static_cast<unsigned>(seed)) + ".ckpt";
}

std::string run_lock_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  return out_dir + "/checkpoints/" + run_stem(agent, static_cast<unsigned>(seed)) + ".lock";
}

bool lock_run(const std::string& out_dir, const std::string& agent, std::uint64_t seed,
              nasdqn_host::FileLock* lock, std::string* error) {
  const std::string path = run_lock_path(out_dir, agent, seed);
  std::string holder;
  switch (lock->acquire(path, &holder, error)) {
    case nasdqn_host::FileLock::Result::kLocked:
      return true;
    case nasdqn_host::FileLock::Result::kBusy:
      *error = run_stem(agent, static_cast<unsigned>(seed)) + " is being run by " + holder + " (lock " + path +
               "); not starting it twice";
      return false;
    case nasdqn_host::FileLock::Result::kFailed:
      break;
  }
  return false;
}

bool load_checkpoint(const std::string& path, nasdqn::Trainer& t, std::string* error) {
  std::string bytes;
  if (nasdqn_host::read_file(path, &bytes, error) != nasdqn_host::ReadResult::kRead) return false;
  const nasdqn::Status s =
      nasdqn::checkpoint_load(t, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  if (!s.ok()) {
    *error = "checkpoint " + path + " refused: " + s.message;
    return false;
  }
  return true;
}

bool save_checkpoint(const std::string& path, const nasdqn::Trainer& t, std::vector<std::uint8_t>* buffer,
                     std::string* error) {
  std::size_t written = 0;
  const nasdqn::Status s = nasdqn::checkpoint_save(t, buffer->data(), buffer->size(), &written);
  if (!s.ok()) {
    *error = s.message;
    return false;
  }
  return nasdqn_host::write_file_atomic(path, buffer->data(), written, error);
}

bool check_resumable(const RunSpec& spec, ResumeKind* kind, std::string* error) {
  const std::string stem = run_stem(spec.agent, static_cast<unsigned>(spec.seed));
  RunJsonState state;
  if (!read_run_json_state(run_json_path(spec.out_dir, stem), &state, error)) return false;
  if (state.finished) {
    *kind = ResumeKind::kFinished;
    return true;
  }
  const std::string ckpt = checkpoint_path(spec.out_dir, spec.agent, spec.seed);
  if (!nasdqn_host::path_exists(ckpt)) {
    *kind = ResumeKind::kFromStart;
    return true;
  }
  OwnedTrainer probe;
  if (!make_trainer(spec.config, &probe, error)) return false;
  if (!load_checkpoint(ckpt, *probe.trainer, error)) return false;
  *kind = ResumeKind::kFromCheckpoint;
  return true;
}

}  // namespace nasdqn_app
