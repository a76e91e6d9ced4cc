// Compiled by a user's flags (plain -O2, no -ffp-contract=off): the library's
// results must not depend on them, and the public headers must compile.
#include <cstdio>
#include <cstdlib>

#include <nasdqn/golden.h>
#include <nasdqn/trainer.h>

int main() {
  nasdqn::TrainerConfig config = nasdqn::golden_config(2);
  std::size_t bytes = 0;
  if (!nasdqn::trainer_storage_bytes(config, &bytes).ok()) return 1;
  void* storage = std::aligned_alloc(nasdqn::kStorageAlignment,
                                     (bytes + 63) / 64 * 64);
  static nasdqn::Trainer trainer;
  const nasdqn::Status s = nasdqn::trainer_init(&trainer, config, storage, bytes);
  if (!s.ok()) {
    std::printf("init failed: %s\n", s.message);
    return 1;
  }
  nasdqn::trainer_run_episode(trainer, nullptr);
  std::printf("user app: one episode, %u steps\n", static_cast<unsigned>(trainer.total_steps));
  std::free(storage);
  return trainer.total_steps == 40 ? 0 : 1;
}
