#include "checkpoint_target.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include "nasdqn/checkpoint.h"
#include "nasdqn/golden.h"
#include "nasdqn/trainer.h"

namespace nasdqn_fuzz {
namespace {

// Small enough that a checkpoint is a few KB (fast fuzzing), with a search
// space so that every part of the format is present.
nasdqn::TrainerConfig fuzz_config() {
  nasdqn::TrainerConfig c = nasdqn::golden_config(0);
  constexpr std::uint16_t kLayers[] = {1, 2};
  constexpr std::uint16_t kUnits[] = {3, 5};
  constexpr nasdqn::Activation kActs[] = {nasdqn::Activation::kRelu, nasdqn::Activation::kTanh};
  c.space = nasdqn::cartesian_search_space(kLayers, 2, kUnits, 2, kActs, 2);
  c.plant.pendulum.horizon = 10;
  c.dqn.replay_capacity = 24;
  c.dqn.learning_starts = 8;
  c.dqn.batch_size = 4;
  c.interval_episodes = 2;
  c.total_episodes = 8;
  c.probe_states = 2;
  return c;
}

struct Box {
  nasdqn::Trainer trainer;
  void* storage = nullptr;
  std::size_t bytes = 0;
  Box() {
    const nasdqn::TrainerConfig c = fuzz_config();
    if (!nasdqn::trainer_storage_bytes(c, &bytes).ok()) std::abort();
    storage = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
    if (!nasdqn::trainer_init(&trainer, c, storage, bytes).ok()) std::abort();
  }
};

Box& box() {
  static Box b;
  return b;
}
}  // namespace

namespace {
void try_load(const std::vector<std::uint8_t>& input) {
  nasdqn::TrainerConfig config;
  (void)nasdqn::checkpoint_read_config(input.data(), input.size(), &config);
  Box& b = box();
  if (nasdqn::checkpoint_load(b.trainer, input.data(), input.size()).ok()) {
    // An accepted state must be usable: step it and save it again. Finite
    // but huge weights may diverge within the three steps; then, and only
    // then, the save is refused.
    for (int k = 0; k < 3; ++k) nasdqn::trainer_step(b.trainer, nullptr);
    std::vector<std::uint8_t> again(nasdqn::checkpoint_size(b.trainer));
    std::size_t written = 0;
    const nasdqn::Status saved = nasdqn::checkpoint_save(b.trainer, again.data(), again.size(), &written);
    const bool refused_as_diverged =
        nasdqn::trainer_diverged(b.trainer) && saved.code == nasdqn::StatusCode::kFailedPrecondition;
    if (!saved.ok() && !refused_as_diverged) std::abort();
  }
}
}  // namespace

void checkpoint_one(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> input(data, data + size);
  try_load(input);
  // The same bytes with their CRC field made valid, so that mutations also
  // reach the structural validation behind the CRC check.
  if (size >= 4) {
    const std::uint32_t crc = nasdqn::crc32(input.data(), size - 4);
    for (std::size_t k = 0; k < 4; ++k) input[size - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
    try_load(input);
  }
}

bool write_checkpoint_seeds(const std::string& out_dir, int* count) {
  std::vector<std::uint8_t> buf(1 << 20);
  *count = 0;
  for (std::uint32_t steps : {0u, 5u, 17u, 20u, 33u, 40u, 61u, 79u}) {
    Box fresh;
    for (std::uint32_t k = 0; k < steps; ++k) nasdqn::trainer_step(fresh.trainer, nullptr);
    std::size_t written = 0;
    const bool ok = nasdqn::checkpoint_save(fresh.trainer, buf.data(), buf.size(), &written).ok();
    std::free(fresh.storage);
    if (!ok) return false;
    std::ofstream(out_dir + "/seed-" + std::to_string(steps), std::ios::binary)
        .write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(written));
    ++*count;
  }
  // Two extreme states: a NaN weight (the loader refuses it) and finite
  // weights so large that the next updates may overflow (loaded; if the
  // trainer then diverges, its save is refused, which the target accepts).
  for (const float weight : {std::numeric_limits<float>::quiet_NaN(), 1e30f}) {
    Box fresh;
    for (std::uint32_t k = 0; k < 40; ++k) nasdqn::trainer_step(fresh.trainer, nullptr);
    const std::size_t n = nasdqn::param_count(fresh.trainer.online.arch);
    for (std::size_t k = 0; k < n; ++k) fresh.trainer.online.params[k] = weight;
    std::size_t written = 0;
    const bool ok = nasdqn::checkpoint_save(fresh.trainer, buf.data(), buf.size(), &written).ok();
    std::free(fresh.storage);
    if (!ok) return false;
    std::ofstream(out_dir + (weight == weight ? "/seed-huge-weights" : "/seed-nan-weights"), std::ios::binary)
        .write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(written));
    ++*count;
  }
  return true;
}

}  // namespace nasdqn_fuzz
