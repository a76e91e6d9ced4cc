// The library's only source of randomness: xoshiro128** seeded by splitmix64.
//
// Why these: xoshiro128** needs only 32-bit shifts, rotates and one multiply,
// so it is cheap on a Cortex-M; splitmix64 turns any 64-bit seed (including 0)
// into a well-mixed state. Every draw below is defined bit for bit in
// lib/src/rng.cpp: no std::*_distribution (whose output differs between
// standard libraries), no modulo bias, no time or address seeding.
//
// Streams: each purpose (environment resets, exploration, replay sampling,
// weight init, controller, ...) gets its own generator derived from
// (master seed, stream id), so two agents given the same master seed face the
// same sequence of initial states no matter how many exploration or replay
// draws each of them makes.
#pragma once

#include <cstdint>

namespace nasdqn {

struct Rng {
  std::uint32_t s[4];  // xoshiro128** state; never all zero
};

enum class RngStream : std::uint32_t {
  kEnvironment = 1,  // initial states of episodes
  kExploration = 2,  // epsilon-greedy draws
  kReplay = 3,       // minibatch indices
  kWeightInit = 4,   // network initialisation (also on architecture switches)
  kController = 5,   // architecture sampling
  kProbe = 6,        // the fixed probe states used to measure Q drift
  kEvaluation = 7,   // greedy evaluation rollouts
  kDistill = 8,      // replay states drawn for distillation on a switch
  kGrowEvaluation = 9,  // grow's own check start states and random-policy return
};

// splitmix64: one step of the sequence, advancing *state.
std::uint64_t splitmix64_next(std::uint64_t* state);

// A generator seeded from a 64-bit value via splitmix64.
Rng rng_from_seed(std::uint64_t seed);

// The generator for one purpose of one run.
Rng rng_for_stream(std::uint64_t master_seed, RngStream stream);

// Next raw 32-bit output.
std::uint32_t rng_next_u32(Rng& rng);

// Uniform float in [0, 1): the top 24 bits of a draw times 2^-24, so every
// value is exactly representable and 1.0 is never returned.
float rng_uniform01(Rng& rng);

// Uniform float in [lo, hi): lo + (hi - lo) * u, evaluated in that order.
float rng_uniform(Rng& rng, float lo, float hi);

// Uniform integer in [0, bound) without modulo bias (Lemire's multiply and
// reject). bound must be >= 1; bound 1 returns 0 without drawing.
std::uint32_t rng_below(Rng& rng, std::uint32_t bound);

// Standard normal variate by the Marsaglia polar method, using the library's
// own log and sqrt. Consumes a variable (but deterministic) number of draws.
float rng_normal(Rng& rng);

}  // namespace nasdqn
