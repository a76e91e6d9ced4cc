// The hardware-in-the-loop example's control loop: the firmware owns the
// plant (the rig, hil_rig.h) and calls the trainer through the C API once
// per period, nasdqn_trainer_act with the rig's reading and
// nasdqn_trainer_tell with what the rig did. The same loop runs on the
// host (tests/test_hil.cpp) and in fw_hil under qemu; both must print the
// hash of tests/golden/hil_golden.txt.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/nasdqn.h"

namespace hil {

// Episodes of the example run (M = 3: four architecture updates).
constexpr std::uint32_t kEpisodes = 12;

// Storage the example's trainer needs at most (checked by both builds):
// within the MCU profile's 128 KiB of RAM with the firmware's stack.
constexpr std::size_t kStorageBytes = 96u * 1024u;

// The MCU profile's NAS-DQN (nasdqn_trainer_config_mcu) on the rig,
// described as an external plant: its sizes, reading box, synthetic-state
// box, safe action (voltage 0), reward range and horizon.
int example_config(nasdqn_trainer_config* config);

struct RunResult {
  std::uint64_t hash = 0;  // nasdqn::Hasher over every episode's return bits, then the deployed policy blob
  float returns[kEpisodes] = {};
  std::uint32_t switches = 0;
  std::size_t storage_bytes = 0;  // what nasdqn_trainer_storage_bytes asked for
};

// Trains kEpisodes episodes on the rig in `storage`; `blob` (at least
// `blob_capacity` bytes) receives the deployed policy. A nasdqn status.
int run_example(void* storage, std::size_t storage_bytes, std::uint8_t* blob, std::size_t blob_capacity,
                RunResult* out);

}  // namespace hil
