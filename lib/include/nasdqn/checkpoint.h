// Whole-state checkpoints of a trainer, into and out of caller-owned bytes.
//
// A checkpoint holds everything that decides the future of a run: the
// configuration it was made with, the online and target weights (a race's:
// every candidate's), the controller (eps_k, scores, C_best), every PRNG
// stream, the replay ring's contents in age order, the counters and the
// environment mid-episode.
// Restoring it into a trainer initialised with the same configuration and
// stepping on gives bit-identical results to never having stopped. It can be
// taken at any step, not only at episode ends.
//
// Format (all integers little-endian, floats as their IEEE bit patterns):
//   magic "NDQNCKPT" | u32 version | u32 reserved (0) | u64 payload length
//   | payload | u32 CRC-32 (IEEE 802.3, of every byte before it)
// The payload starts with the full configuration and the stored dimensions
// (max parameters, replay capacity, search-space size, current parameter
// count, replay size), then the state. Loading validates the frame, the CRC,
// the configuration and every value's range first, and only then writes to
// the trainer: a refused checkpoint leaves the trainer exactly as it was.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/crc32.h"  // the frame's integrity check
#include "nasdqn/status.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

// Version 2 added the transfer configuration, the distillation PRNG stream
// and the network a finished run deploys; version 3 the grow and deploy
// configuration, grow's state and its kept networks; version 4 the race and
// select configuration, the race's state and every candidate's online and
// target network; version 5 dqn.finite_check_every and the running
// episode's loss sum; version 6 the plant (its kind and CartPole's
// parameters), the plant's state as its own number of values, and the
// transitions at the plant's observation size; version 7 writes the
// configuration as the field table lists it (nasdqn/config_fields.h);
// version 8 starts the payload with the table's fingerprint, so that a
// build with other fields refuses a checkpoint by name (adding a field
// needs no new version). Versions 1 to 7 are refused by name.
constexpr std::uint32_t kCheckpointVersion = 8;

// Bytes a checkpoint of any state of a trainer with `config` can need: the
// size to reserve once. Fails for an invalid configuration.
Status checkpoint_capacity(const TrainerConfig& config, std::size_t* bytes);

// Exact bytes checkpoint_save will write for the trainer's current state.
std::size_t checkpoint_size(const Trainer& trainer);

// Writes the checkpoint; *written receives its length. kBufferTooSmall (and
// nothing written) when `capacity` is less than checkpoint_size();
// kFailedPrecondition (nothing written) for a trainer that diverged.
Status checkpoint_save(const Trainer& trainer, std::uint8_t* out, std::size_t capacity,
                       std::size_t* written);

// Restores a checkpoint into `trainer`, which must have been initialised
// (trainer_init) with the configuration the checkpoint was made with.
Status checkpoint_load(Trainer& trainer, const std::uint8_t* data, std::size_t size);

// Reads only the configuration stored in a checkpoint (after validating the
// frame and CRC), e.g. to initialise a trainer to load it into.
Status checkpoint_read_config(const std::uint8_t* data, std::size_t size, TrainerConfig* config);


}  // namespace nasdqn
