// Replay ring: wrap-around, age order, prune to the newest fraction,
// sampling, and the packed slot of any observation size.
#include <doctest/doctest.h>

#include <vector>

#include "nasdqn/replay.h"

using namespace nasdqn;

namespace {
constexpr std::uint32_t kN = 3;  // the pendulum's observation size
constexpr std::size_t kWords = replay_slot_words(kN);

Transition tagged(int tag) {
  Transition t{};
  t.reward = static_cast<float>(tag);
  t.action = static_cast<std::uint8_t>(tag % 3);
  return t;
}
}  // namespace

TEST_CASE("capacity zero or null storage is an init error") {
  ReplayBuffer r;
  float slot[kWords];
  CHECK(replay_init(&r, slot, 0, kN).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, nullptr, 4, kN).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, slot, 1, 0).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, slot, 1, kMaxObservationSize + 1u).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, slot, 1, kN).ok());
  CHECK(replay_slot_bytes(3) == 32u);  // the pendulum's transition
}

TEST_CASE("push fills, then overwrites the oldest; replay_at is age-ordered") {
  std::vector<float> slots(5 * kWords);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 5, kN).ok());
  for (int k = 0; k < 3; ++k) replay_push(r, tagged(k));
  CHECK(r.size == 3u);
  CHECK(replay_at(r, 0).reward == 0.0f);
  CHECK(replay_at(r, 2).reward == 2.0f);
  for (int k = 3; k < 12; ++k) replay_push(r, tagged(k));
  CHECK(r.size == 5u);
  for (std::uint32_t i = 0; i < 5; ++i) CHECK(replay_at(r, i).reward == static_cast<float>(7 + i));
}

TEST_CASE("keep_newest keeps floor(size * fraction) newest transitions, without moving data") {
  std::vector<float> slots(8 * kWords);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 8, kN).ok());
  for (int k = 0; k < 11; ++k) replay_push(r, tagged(k));  // holds 3..10, wrapped
  const float* before = replay_at(r, 7).state;
  replay_keep_newest(r, 0.25f);
  CHECK(r.size == 2u);
  CHECK(replay_at(r, 0).reward == 9.0f);
  CHECK(replay_at(r, 1).reward == 10.0f);
  CHECK(replay_at(r, 1).state == before);
  // New pushes continue after the newest and the window grows again.
  replay_push(r, tagged(11));
  CHECK(r.size == 3u);
  CHECK(replay_at(r, 0).reward == 9.0f);
  CHECK(replay_at(r, 2).reward == 11.0f);
  CHECK(replay_kept_count(40000, 0.25f) == 10000u);
  CHECK(replay_kept_count(7, 0.25f) == 1u);
  CHECK(replay_kept_count(3, 0.25f) == 0u);
  CHECK(replay_kept_count(50, 1.0f) == 50u);
  CHECK(replay_kept_count(50, 0.0f) == 0u);
}

TEST_CASE("sampling is uniform over the held window, with replacement") {
  std::vector<float> slots(10 * kWords);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 10, kN).ok());
  for (int k = 0; k < 14; ++k) replay_push(r, tagged(k));
  replay_keep_newest(r, 0.5f);  // window of 5: transitions 9..13
  Rng rng = rng_from_seed(8);
  int counts[5] = {};
  for (int k = 0; k < 50000; ++k) {
    const std::uint32_t i = replay_sample_index(r, rng);
    REQUIRE(i < 5u);
    counts[i] += 1;
    const float tag = replay_at(r, i).reward;
    REQUIRE(tag >= 9.0f);
    REQUIRE(tag <= 13.0f);
  }
  for (int c : counts) CHECK(c == doctest::Approx(10000).epsilon(0.05));
}

TEST_CASE("a slot holds exactly its plant's observation: every size round-trips, neighbours untouched") {
  for (std::uint32_t n = 1; n <= kMaxObservationSize; ++n) {
    CAPTURE(n);
    const std::size_t words = replay_slot_words(n);
    CHECK(words == 2u * n + 2u);
    std::vector<float> storage(3 * words + 1, -7.0f);  // one guard word after the ring
    ReplayBuffer r;
    REQUIRE(replay_init(&r, storage.data(), 3, n).ok());
    for (int k = 0; k < 5; ++k) {
      Transition t;
      for (std::uint32_t d = 0; d < kMaxObservationSize; ++d) {
        t.state[d] = static_cast<float>(100 * k + static_cast<int>(d));
        t.next_state[d] = -static_cast<float>(100 * k + static_cast<int>(d));
      }
      t.reward = 0.5f * static_cast<float>(k);
      t.action = static_cast<std::uint8_t>(k % 7);
      t.end = static_cast<TransitionEnd>(k % kTransitionEndCount);
      replay_push(r, t);
    }
    CHECK(storage.back() == -7.0f);
    for (std::uint32_t i = 0; i < 3; ++i) {
      const int k = 2 + static_cast<int>(i);
      const TransitionView v = replay_at(r, i);
      const Transition c = replay_copy(r, i);
      for (std::uint32_t d = 0; d < n; ++d) {
        CHECK(v.state[d] == static_cast<float>(100 * k + static_cast<int>(d)));
        CHECK(c.next_state[d] == -static_cast<float>(100 * k + static_cast<int>(d)));
      }
      for (std::uint32_t d = n; d < kMaxObservationSize; ++d) CHECK(c.state[d] == 0.0f);
      CHECK(v.reward == 0.5f * static_cast<float>(k));
      CHECK(v.action == static_cast<std::uint8_t>(k % 7));
      CHECK(v.end == static_cast<TransitionEnd>(k % kTransitionEndCount));
    }
    Transition edited = replay_copy(r, 1);
    edited.end = TransitionEnd::kTerminated;
    edited.reward = 42.0f;
    replay_overwrite(r, 1, edited);
    CHECK(replay_at(r, 1).end == TransitionEnd::kTerminated);
    CHECK(replay_at(r, 1).reward == 42.0f);
    CHECK(replay_at(r, 0).reward == 1.0f);
    CHECK(replay_at(r, 2).reward == 2.0f);
  }
}
