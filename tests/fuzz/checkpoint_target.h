// The checkpoint loader as a fuzz target, shared by the libFuzzer binary
// (fuzz_checkpoint.cpp) and the regression runner (replay_inputs.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace nasdqn_fuzz {

// Feeds one input to the loader twice: as it is, and with its CRC field
// recomputed, so that mutations reach the structural validation behind the
// CRC check instead of being rejected by it at once. An accepted input is
// stepped and saved again.
void load_one(const std::uint8_t* data, std::size_t size);

// A real checkpoint of the fuzz configuration, mid-episode, for seeding
// (written to `out`, capacity bytes; returns the length or 0).
std::size_t make_seed(std::uint32_t steps, std::uint8_t* out, std::size_t capacity);

}  // namespace nasdqn_fuzz
