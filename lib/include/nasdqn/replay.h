// The replay memory D: a ring of fixed capacity over caller-owned storage.
//
// push() overwrites the oldest transition once full; sampling is uniform with
// replacement; keep_newest() implements the paper's prune-on-switch by
// shrinking the logical window, so it moves no data and allocates nothing.
//
// A slot is packed for the plant's observation size n: the state (n floats),
// the next state (n floats), the reward, then one word holding the action
// (its first byte) and how the episode went on (its second): (2n + 2) x 4
// bytes, 32 for the pendulum.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nasdqn/plant.h"
#include "nasdqn/rng.h"
#include "nasdqn/status.h"

namespace nasdqn {

// How the episode went on after a transition. The replay keeps the
// distinction and the learner decides from it (transition_bootstraps): a
// terminal state has no future to bootstrap from, a time limit cut one that
// had (Pardo et al. 2018, "Time Limits in Reinforcement Learning").
enum class TransitionEnd : std::uint8_t {
  kContinues = 0,   // the episode went on
  kTerminated = 1,  // it ended in a terminal state
  kTruncated = 2,   // a time limit cut it
};
constexpr std::uint8_t kTransitionEndCount = 3;

// Whether the target bootstraps from next_state: always when the episode
// went on, never after a terminal state, after a time limit only when
// `bootstrap_on_time_limit` (dqn.bootstrap_on_time_limit).
constexpr bool transition_bootstraps(TransitionEnd end, bool bootstrap_on_time_limit) {
  return end == TransitionEnd::kContinues || (end == TransitionEnd::kTruncated && bootstrap_on_time_limit);
}

// One transition by value, room for any plant's observation; the replay
// copies its first observation_size values of each state.
struct Transition {
  float state[kMaxObservationSize] = {};
  float next_state[kMaxObservationSize] = {};
  float reward = 0.0f;
  std::uint8_t action = 0;
  TransitionEnd end = TransitionEnd::kContinues;
};

// A held transition where it lies in the ring.
struct TransitionView {
  const float* state;       // observation_size floats
  const float* next_state;  // observation_size floats
  float reward;
  std::uint8_t action;
  TransitionEnd end;
};

// 32-bit words of one slot for an observation size.
constexpr std::size_t replay_slot_words(std::uint32_t observation_size) {
  return 2u * static_cast<std::size_t>(observation_size) + 2u;
}
constexpr std::size_t replay_slot_bytes(std::uint32_t observation_size) {
  return replay_slot_words(observation_size) * 4u;
}

struct ReplayBuffer {
  float* words = nullptr;             // capacity x slot words
  std::uint32_t observation_size = 0;
  std::uint32_t capacity = 0;
  std::uint32_t head = 0;  // slot the next push writes
  std::uint32_t size = 0;  // transitions held, <= capacity
};

// Binds the ring to caller-owned storage of capacity x
// replay_slot_words(observation_size) floats and empties it.
Status replay_init(ReplayBuffer* replay, float* storage, std::uint32_t capacity, std::uint32_t observation_size);

void replay_push(ReplayBuffer& replay, const Transition& t);

// The i-th held transition in age order: 0 is the oldest, size-1 the newest.
TransitionView replay_at(const ReplayBuffer& replay, std::uint32_t i);

// A copy of the i-th held transition.
Transition replay_copy(const ReplayBuffer& replay, std::uint32_t i);

// Overwrites the i-th held transition (age order) in place.
void replay_overwrite(ReplayBuffer& replay, std::uint32_t i, const Transition& t);

// One uniform index into the held window (0 = oldest), drawn from `rng`.
std::uint32_t replay_sample_index(const ReplayBuffer& replay, Rng& rng);

// Keeps the newest floor(size * fraction) transitions (fraction in [0, 1]).
void replay_keep_newest(ReplayBuffer& replay, float fraction);

// The same count keep_newest() would keep, for planning and tests.
std::uint32_t replay_kept_count(std::uint32_t size, float fraction);

}  // namespace nasdqn
