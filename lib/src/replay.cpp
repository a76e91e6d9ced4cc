#include "nasdqn/replay.h"

#include <cstring>

#include "dassert.h"

namespace nasdqn {
namespace {

// Ring slot of the i-th held transition. The oldest held slot is
// head - size (mod capacity); computed without going negative in unsigned
// arithmetic.
std::uint32_t slot_of(const ReplayBuffer& r, std::uint32_t i) {
  std::uint32_t slot = r.head + (r.capacity - r.size) + i;
  if (slot >= r.capacity) slot -= r.capacity;
  if (slot >= r.capacity) slot -= r.capacity;
  return slot;
}

float* slot_words(const ReplayBuffer& r, std::uint32_t slot) {
  return r.words + static_cast<std::size_t>(slot) * replay_slot_words(r.observation_size);
}

void write_slot(const ReplayBuffer& r, std::uint32_t slot, const Transition& t) {
  const std::uint32_t n = r.observation_size;
  float* w = slot_words(r, slot);
  for (std::uint32_t d = 0; d < n; ++d) {
    w[d] = t.state[d];
    w[n + d] = t.next_state[d];
  }
  w[2u * n] = t.reward;
  // The last word's bytes: action, end, two zero bytes.
  unsigned char tail[4] = {t.action, static_cast<unsigned char>(t.end), 0u, 0u};
  std::memcpy(&w[2u * n + 1u], tail, sizeof tail);
}

}  // namespace

Status replay_init(ReplayBuffer* replay, float* storage, std::uint32_t capacity, std::uint32_t observation_size) {
  if (capacity == 0u) {
    return make_error(StatusCode::kInvalidArgument, "replay.capacity must be >= 1");
  }
  if (observation_size < 1u || observation_size > kMaxObservationSize) {
    return make_error(StatusCode::kInvalidArgument, "replay observation size must be in 1..8");
  }
  if (storage == nullptr) {
    return make_error(StatusCode::kInvalidArgument, "replay storage is null");
  }
  replay->words = storage;
  replay->observation_size = observation_size;
  replay->capacity = capacity;
  replay->head = 0;
  replay->size = 0;
  return ok_status();
}

void replay_push(ReplayBuffer& r, const Transition& t) {
  write_slot(r, r.head, t);
  r.head = r.head + 1u == r.capacity ? 0u : r.head + 1u;
  if (r.size < r.capacity) r.size += 1u;
}

TransitionView replay_at(const ReplayBuffer& r, std::uint32_t i) {
  const std::uint32_t n = r.observation_size;
  const float* w = slot_words(r, slot_of(r, i));
  unsigned char tail[4];
  std::memcpy(tail, &w[2u * n + 1u], sizeof tail);
  return TransitionView{w, w + n, w[2u * n], tail[0], static_cast<TransitionEnd>(tail[1])};
}

Transition replay_copy(const ReplayBuffer& r, std::uint32_t i) {
  const TransitionView v = replay_at(r, i);
  Transition t;
  for (std::uint32_t d = 0; d < r.observation_size; ++d) {
    t.state[d] = v.state[d];
    t.next_state[d] = v.next_state[d];
  }
  t.reward = v.reward;
  t.action = v.action;
  t.end = v.end;
  return t;
}

void replay_overwrite(ReplayBuffer& r, std::uint32_t i, const Transition& t) {
  NASDQN_DASSERT(i < r.size);
  write_slot(r, slot_of(r, i), t);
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
