// The policy blob loader as a fuzz target, shared by the libFuzzer binary
// (fuzz_policy.cpp) and the regression runner (replay_inputs.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace nasdqn_fuzz {

// Feeds one input to the loader twice, as it is and with its CRC field
// recomputed (so mutations reach the checks behind the CRC). An accepted
// blob must be accepted by policy_blob_arch too, refused with storage one
// float short, saved back to the very same bytes, and must run: greedy
// actions and Q-values, a short greedy evaluation. Aborts otherwise.
void policy_one(const std::uint8_t* data, std::size_t size);

// Seeds: the fixture run's policy files (tests/app/data/run-dir/policies)
// and blobs the library writes for networks of every activation and a few
// shapes. False when a fixture is missing or refused.
bool write_policy_seeds(const std::string& out_dir, const std::string& fixture_dir, int* count);

}  // namespace nasdqn_fuzz
