// The replay memory D: a ring of fixed capacity over caller-owned slots.
//
// push() overwrites the oldest transition once full; sampling is uniform with
// replacement; keep_newest() implements the paper's prune-on-switch by
// shrinking the logical window, so it moves no data and allocates nothing.
#pragma once

#include <cstdint>

#include "nasdqn/pendulum.h"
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

struct Transition {
  float state[kObservationSize];
  float next_state[kObservationSize];
  float reward;
  std::uint8_t action;
  TransitionEnd end;
};

// Whether the target bootstraps from next_state: always when the episode
// went on, never after a terminal state, after a time limit only when
// `bootstrap_on_time_limit` (dqn.bootstrap_on_time_limit).
constexpr bool transition_bootstraps(TransitionEnd end, bool bootstrap_on_time_limit) {
  return end == TransitionEnd::kContinues || (end == TransitionEnd::kTruncated && bootstrap_on_time_limit);
}

struct ReplayBuffer {
  Transition* slots = nullptr;
  std::uint32_t capacity = 0;
  std::uint32_t head = 0;  // slot the next push writes
  std::uint32_t size = 0;  // transitions held, <= capacity
};

// Binds the ring to `capacity` caller-owned slots and empties it.
Status replay_init(ReplayBuffer* replay, Transition* slots, std::uint32_t capacity);

void replay_push(ReplayBuffer& replay, const Transition& t);

// The i-th held transition in age order: 0 is the oldest, size-1 the newest.
const Transition& replay_at(const ReplayBuffer& replay, std::uint32_t i);

// One uniform index into the held window (0 = oldest), drawn from `rng`.
std::uint32_t replay_sample_index(const ReplayBuffer& replay, Rng& rng);

// Keeps the newest floor(size * fraction) transitions (fraction in [0, 1]).
void replay_keep_newest(ReplayBuffer& replay, float fraction);

// The same count keep_newest() would keep, for planning and tests.
std::uint32_t replay_kept_count(std::uint32_t size, float fraction);

}  // namespace nasdqn
