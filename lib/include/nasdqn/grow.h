// The `grow` agent: a network that grows along a ladder of shapes when its
// learning stalls, without changing what it has learned, and a deployment
// rule that ships the smallest network that controls about as well as the
// best one.
//
// Why: Algorithm 1 scores each architecture on the interval in which it
// happened to train, so its scores measure *when* a network ran as much as
// how good it is. Growing one network through exact, function-preserving
// steps (nasdqn/transfer.h) keeps every weight, the target network, its sync
// schedule and the whole replay memory: the grown network starts exactly
// where the smaller one stopped, and the question "did the larger network
// help?" is asked at the same moment of one learning run.
//
// The check, every `interval_episodes` episodes (and after the final one):
//   e      = mean greedy return of the online network over `eval_episodes`
//            fixed start states (drawn once at init from the grow-evaluation
//            PRNG stream, never the report's evaluation stream, so selecting
//            on it cannot flatter the report);
//   scale  = bound - random, where bound = horizon x 1 (the pendulum's reward
//            cos(theta) - lambda tau^2 is at most 1 per step) and random is
//            the mean return of uniformly random actions from the same start
//            states (measured once at init). Every tolerance is a share of
//            this scale, so it means the same on balance (returns near 200)
//            and on swing-up (returns near 0, or below).
//   best_r = the best e seen on the current rung r.
// Plateau: at least patience + 1 checks on rung r, and best_r improved by at
//   most tol x scale over the last `patience` checks ("no longer improving").
// Ceiling: bound - best_r <= tol x scale ("nothing left to gain": a return
//   that close to the bound cannot improve by more than the tolerance, so
//   a larger network cannot be told to help).
// Helped: r == 0, or best_r > best_{r-1} + tol x scale (the last growth
//   bought more than the tolerance).
// On a plateau: when the last growth did not help (and stop_when_unhelped
//   is set), growth stops for good (frozen): "no longer improving" after a growth that bought nothing is
//   not "could do better". Otherwise, below the ceiling and with a rung
//   left, the network grows one rung. Never after the final episode, never
//   back: it never shrinks.
// A growth raises epsilon-greedy's epsilon to at least `epsilon_on_growth`,
//   so the larger network explores again (by the time a network has grown,
//   a per-episode decay has usually brought epsilon near its floor).
//
// Every network the run passes through is kept: each rung's best-evaluated
// network and its evaluation (a snapshot per rung in the trainer's storage),
// so the deployment rules of nasdqn/deploy.h can pick among them.
#pragma once

#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/status.h"

namespace nasdqn {

constexpr std::uint16_t kMaxLadderRungs = 8;
constexpr std::uint32_t kMaxGrowEvalEpisodes = 256;
constexpr std::uint32_t kMaxGrowPatience = 16;

// A sequence of shapes, smallest first.
struct ArchLadder {
  ArchConfig rungs[kMaxLadderRungs] = {};
  std::uint16_t size = 0;
};

// ReLU 2x32 -> 2x64 -> 3x64 -> 3x128 -> 4x128: the paper's three fixed
// networks with an exact step between each pair.
constexpr ArchLadder default_grow_ladder() {
  ArchLadder l{};
  const ArchConfig rungs[] = {{2, 32, Activation::kRelu},
                              {2, 64, Activation::kRelu},
                              {3, 64, Activation::kRelu},
                              {3, 128, Activation::kRelu},
                              {4, 128, Activation::kRelu}};
  for (const ArchConfig& c : rungs) l.rungs[l.size++] = c;
  return l;
}

struct GrowConfig {
  ArchLadder ladder = default_grow_ladder();
  // Episodes between checks. 50 on the paper's 2000-episode run: a growth
  // must come early, while epsilon-greedy still explores (0.995 per episode
  // leaves about 0.08 at episode 500), and checks 100 episodes apart already
  // grew too late on swing-up in a prototype.
  std::uint32_t interval_episodes = 50;
  // Greedy episodes per check, 1..kMaxGrowEvalEpisodes. 30 x 200 steps of
  // forward passes only: a few percent of an interval's training work.
  std::uint32_t eval_episodes = 30;
  // Checks without improvement that make a plateau, 0..kMaxGrowPatience
  // (0: every check is a plateau). 2 checks = 100 episodes by default.
  std::uint32_t patience = 2;
  // The plateau, ceiling and helped tests' tolerance, as a share of
  // scale = bound - random, [0, 1].
  float plateau_tolerance = 0.02f;
  // Epsilon-greedy's epsilon is raised to at least this on a growth, [0, 1]
  // (0: left as it is).
  float epsilon_on_growth = 0.3f;
  // Stop growing for good once a growth did not help (the helped test);
  // false: grow on every plateau below the ceiling until the ladder ends.
  // Off by default: on swing-up a grown network often needs more than its
  // first plateau to pass the rung below (a pilot froze at 2x64 with a
  // greedy return of 12, where the same seed climbing on reached 4x128), so
  // "not yet better" is no proof that growth cannot help; the ceiling test
  // is what stops growth where a small network already controls.
  bool stop_when_unhelped = false;
};

// Checks the ladder and every value: 1..kMaxLadderRungs rungs, each a valid
// shape, each step a strict growth that transfer_is_exact accepts (a ReLU
// step may widen, deepen or both; tanh and LeakyReLU steps only widen).
Status grow_config_validate(const GrowConfig& config);

// The agent's state, in the trainer (pointers into its storage block).
struct GrowState {
  float* eval_starts = nullptr;               // eval_episodes x the plant's state (pendulum: theta, omega)
  float* snapshots[kMaxLadderRungs] = {};     // each rung's best-evaluated network
  float snapshot_eval[kMaxLadderRungs] = {};  // its evaluation e (= best_r)
  bool snapshot_kept[kMaxLadderRungs] = {};   // the rung has been evaluated
  float bound = 0.0f;          // horizon x 1
  float random_return = 0.0f;  // uniformly random actions, same start states
  // best_r after each of the last checks on the rung, a ring indexed by
  // (check on the rung - 1) mod (kMaxGrowPatience + 1).
  float best_history[kMaxGrowPatience + 1] = {};
  std::uint32_t checks_on_rung = 0;
  std::uint32_t checks = 0;
  std::uint32_t growths = 0;
  bool frozen = false;         // a growth did not help: no more growth
};

// One line per refused step, e.g. "grow.ladder step 2x64-tanh -> 3x64-tanh
// is not exact (tanh and leaky_relu may only widen)".
Status arch_ladder_validate(const ArchLadder& ladder);

}  // namespace nasdqn
