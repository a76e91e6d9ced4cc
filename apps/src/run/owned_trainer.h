// Host-side ownership of the library's caller-provided memory: one aligned
// storage block, and a trainer initialised in it. Every host path that
// trains (runs, resume checks, the benchmark) or runs the golden scenario
// gets its memory here, so the sizing and alignment live in one place.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <string>

#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};
using AlignedBlock = std::unique_ptr<void, FreeDeleter>;

// `bytes` rounded up to the library's storage alignment (64).
AlignedBlock aligned_block(std::size_t bytes);

// A trainer with its storage block: the one host allocation of a run.
struct OwnedTrainer {
  AlignedBlock storage;
  std::unique_ptr<nasdqn::Trainer> trainer;
};

// Sizes, allocates and initialises; false with the library's message.
bool make_trainer(const nasdqn::TrainerConfig& config, OwnedTrainer* out, std::string* error);

}  // namespace nasdqn_app
