// Replay ring: wrap-around, age order, prune to the newest fraction, sampling.
#include <doctest/doctest.h>

#include <vector>

#include "nasdqn/replay.h"

using namespace nasdqn;

namespace {
Transition tagged(int tag) {
  Transition t{};
  t.reward = static_cast<float>(tag);
  t.action = static_cast<std::uint8_t>(tag % 3);
  return t;
}
}  // namespace

TEST_CASE("capacity zero or null storage is an init error") {
  ReplayBuffer r;
  Transition slot[1];
  CHECK(replay_init(&r, slot, 0).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, nullptr, 4).code == StatusCode::kInvalidArgument);
  CHECK(replay_init(&r, slot, 1).ok());
}

TEST_CASE("push fills, then overwrites the oldest; replay_at is age-ordered") {
  std::vector<Transition> slots(5);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 5).ok());
  for (int k = 0; k < 3; ++k) replay_push(r, tagged(k));
  CHECK(r.size == 3u);
  CHECK(replay_at(r, 0).reward == 0.0f);
  CHECK(replay_at(r, 2).reward == 2.0f);
  for (int k = 3; k < 12; ++k) replay_push(r, tagged(k));
  CHECK(r.size == 5u);
  for (std::uint32_t i = 0; i < 5; ++i) CHECK(replay_at(r, i).reward == static_cast<float>(7 + i));
}

TEST_CASE("keep_newest keeps floor(size * fraction) newest transitions, without moving data") {
  std::vector<Transition> slots(8);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 8).ok());
  for (int k = 0; k < 11; ++k) replay_push(r, tagged(k));  // holds 3..10, wrapped
  const Transition* before = &replay_at(r, 7);
  replay_keep_newest(r, 0.25f);
  CHECK(r.size == 2u);
  CHECK(replay_at(r, 0).reward == 9.0f);
  CHECK(replay_at(r, 1).reward == 10.0f);
  CHECK(&replay_at(r, 1) == before);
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
  std::vector<Transition> slots(10);
  ReplayBuffer r;
  REQUIRE(replay_init(&r, slots.data(), 10).ok());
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
