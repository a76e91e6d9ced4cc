// Test helper: a trainer together with its aligned storage block.
#pragma once

#include <cstdlib>
#include <memory>

#include <doctest/doctest.h>

#include "nasdqn/trainer.h"

namespace nasdqn_test {

struct AlignedFree {
  void operator()(void* p) const { std::free(p); }
};

inline std::unique_ptr<void, AlignedFree> aligned_block(std::size_t bytes) {
  const std::size_t rounded = (bytes + 63) / 64 * 64;
  return std::unique_ptr<void, AlignedFree>(std::aligned_alloc(64, rounded == 0 ? 64 : rounded));
}

struct TrainerBox {
  std::unique_ptr<nasdqn::Trainer> trainer{new nasdqn::Trainer()};
  std::unique_ptr<void, AlignedFree> storage;
  std::size_t bytes = 0;

  explicit TrainerBox(const nasdqn::TrainerConfig& config) {
    REQUIRE(nasdqn::trainer_storage_bytes(config, &bytes).ok());
    storage = aligned_block(bytes);
    const nasdqn::Status s = nasdqn::trainer_init(trainer.get(), config, storage.get(), bytes);
    INFO(s.message);
    REQUIRE(s.ok());
  }
  nasdqn::Trainer& operator*() { return *trainer; }
  nasdqn::Trainer* operator->() { return trainer.get(); }
};

}  // namespace nasdqn_test
