#include "owned_trainer.h"

namespace nasdqn_app {

AlignedBlock aligned_block(std::size_t bytes) {
  const std::size_t a = nasdqn::kStorageAlignment;
  const std::size_t rounded = bytes == 0 ? a : (bytes + a - 1) / a * a;
  return AlignedBlock(std::aligned_alloc(a, rounded));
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
