// FNV-1a 64 over values fed field by field, floats by their bit patterns.
//
// Never hash raw struct bytes: padding is unspecified and would leak into
// the hash. Multi-byte values are fed least-significant byte first, so the
// hash is the same on little- and big-endian targets.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/mlp.h"
#include "nasdqn/records.h"

namespace nasdqn {

struct Hasher {
  std::uint64_t state = 0xCBF29CE484222325ull;
};

void hash_u8(Hasher& h, std::uint8_t v);
void hash_u32(Hasher& h, std::uint32_t v);
void hash_u64(Hasher& h, std::uint64_t v);
void hash_f32(Hasher& h, float v);  // the IEEE bit pattern
void hash_floats(Hasher& h, const float* values, std::size_t count);

void hash_arch(Hasher& h, const ArchConfig& arch);
// Architecture, then every parameter in layout order.
void hash_mlp(Hasher& h, const MlpView& net);
// Every field but mean_loss (nasdqn/golden.h says why).
void hash_episode(Hasher& h, const EpisodeRecord& record);
void hash_decision(Hasher& h, const DecisionRecord& record);

}  // namespace nasdqn
