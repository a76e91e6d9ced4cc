#include "nasdqn/replay.h"

#include "dassert.h"

namespace nasdqn {

Status replay_init(ReplayBuffer* replay, Transition* slots, std::uint32_t capacity) {
  if (capacity == 0u) {
    return make_error(StatusCode::kInvalidArgument, "replay.capacity must be >= 1");
  }
  if (slots == nullptr) {
    return make_error(StatusCode::kInvalidArgument, "replay storage is null");
  }
  replay->slots = slots;
  replay->capacity = capacity;
  replay->head = 0;
  replay->size = 0;
  return ok_status();
}

void replay_push(ReplayBuffer& r, const Transition& t) {
  r.slots[r.head] = t;
  r.head = r.head + 1u == r.capacity ? 0u : r.head + 1u;
  if (r.size < r.capacity) r.size += 1u;
}

const Transition& replay_at(const ReplayBuffer& r, std::uint32_t i) {
  // Oldest held slot is head - size (mod capacity); computed without going
  // negative in unsigned arithmetic.
  std::uint32_t slot = r.head + (r.capacity - r.size) + i;
  if (slot >= r.capacity) slot -= r.capacity;
  if (slot >= r.capacity) slot -= r.capacity;
  return r.slots[slot];
}

std::uint32_t replay_sample_index(const ReplayBuffer& r, Rng& rng) {
  NASDQN_DASSERT(r.size > 0u);  // rng_below(0) is undefined; the trainer samples only once D holds learning_starts >= 1
  return rng_below(rng, r.size);
}

std::uint32_t replay_kept_count(std::uint32_t size, float fraction) {
  // Clamp before converting: a float-to-int conversion of an out-of-range
  // value differs between x86 and ARM. size <= 2^24 is exact in float.
  if (!(fraction > 0.0f)) return 0u;
  if (fraction >= 1.0f) return size;
  const float kept = static_cast<float>(size) * fraction;
  const float clamped = kept < 0.0f ? 0.0f : (kept > static_cast<float>(size) ? static_cast<float>(size) : kept);
  return static_cast<std::uint32_t>(clamped);
}

void replay_keep_newest(ReplayBuffer& r, float fraction) {
  r.size = replay_kept_count(r.size, fraction);
}

}  // namespace nasdqn
