// Policy files (DIR/policies/<agent>-seed<K>.policy, see run_files.h) read
// back for `nasdqn export`, `nasdqn evaluate` and the controller example:
// the bytes, validated by the library, and a Policy over a copy of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nasdqn/policy.h"

namespace nasdqn_app {

struct LoadedPolicy {
  std::string blob;            // the file's bytes, exactly
  std::vector<float> storage;  // the Policy's parameters and scratch
  nasdqn::Policy policy;       // points into `storage`

  LoadedPolicy() = default;
  LoadedPolicy(const LoadedPolicy&) = delete;
  LoadedPolicy& operator=(const LoadedPolicy&) = delete;
};

// Reads and validates a policy blob file. False with a one-line *error
// ("cannot read FILE", "FILE: policy blob CRC-32 mismatch ...").
bool load_policy_file(const std::string& path, LoadedPolicy* out, std::string* error);

// "DIR/runs/nas-seed3" (a trailing '/' allowed) -> DIR and the stem
// "nas-seed3". False with *error when the path does not have that shape.
bool parse_run_dir(const std::string& run, std::string* dir, std::string* stem, std::string* error);

// The generated C++ header of `nasdqn export --format header` for a loaded
// policy: the architecture, the parameters as hex-float constexpr arrays
// (exact), and make_policy() building a nasdqn::Policy over them.
std::string policy_header(const LoadedPolicy& policy, const std::string& name_space, const std::string& source);

// A C++ identifier that is not a keyword we would collide with.
bool is_identifier(const std::string& text);

}  // namespace nasdqn_app
