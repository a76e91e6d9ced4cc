#include "run/owned_trainer.h"

#include <cstring>

namespace nasdqn_app {

AlignedBlock aligned_block(std::size_t bytes) {
  const std::size_t a = nasdqn::kStorageAlignment;
  const std::size_t rounded = bytes == 0 ? a : (bytes + a - 1) / a * a;
  void* block = std::aligned_alloc(a, rounded);
  // Touch every page now: the replay ring fills over the first ~250
  // episodes, and untouched pages would make the resident set grow with
  // them. Committed up front, a run's memory is flat from the first step
  // (tests/app/test_memory.cpp), as it is on a device with static storage.
  if (block != nullptr) std::memset(block, 0, rounded);
  return AlignedBlock(block);
}

bool make_trainer(const nasdqn::TrainerConfig& config, OwnedTrainer* out, std::string* error) {
  std::size_t bytes = 0;
  nasdqn::Status s = nasdqn::trainer_storage_bytes(config, &bytes);
  if (s.ok()) {
    out->storage = aligned_block(bytes);
    out->trainer = std::make_unique<nasdqn::Trainer>();
    s = nasdqn::trainer_init(out->trainer.get(), config, out->storage.get(), bytes);
  }
  if (!s.ok()) *error = s.message;
  return s.ok();
}

}  // namespace nasdqn_app
