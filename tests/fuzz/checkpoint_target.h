// The checkpoint loader as a fuzz target, shared by the libFuzzer binary
// (fuzz_checkpoint.cpp) and the regression runner (replay_inputs.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace nasdqn_fuzz {

// Feeds one input to the loader twice: as it is, and with its CRC field
// recomputed, so that mutations reach the structural validation behind the
// CRC check instead of being rejected by it at once. An accepted input is
// stepped and saved again.
void checkpoint_one(const std::uint8_t* data, std::size_t size);

// Seeds: real checkpoints of the fuzz configuration after 0 to 79 steps
// (mid-episode, across an architecture update). False when one cannot be
// made.
bool write_checkpoint_seeds(const std::string& out_dir, int* count);

}  // namespace nasdqn_fuzz
