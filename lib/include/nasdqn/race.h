// The `race` agent (and its control, `random-race`): candidate networks
// that train at the same moment on the same data and are compared at the
// same moment, so that a score measures the architecture, not the moment
// it happened to train in.
//
// Why: Algorithm 1 scores each configuration on the interval in which it
// trained, one configuration at a time: an early configuration meets a
// small replay memory and a high epsilon, a late one a full memory and a
// nearly greedy policy, and the scores compare those moments as much as
// the networks. The race (as SEARL / AgileRL train a population on one
// replay memory) trains K + 1 candidates side by side instead:
//
//   - the incumbent acts (epsilon-greedy, the trainer's epsilon schedule);
//     every transition goes into the one replay memory;
//   - every learning step draws ONE minibatch (dqn_gather, the replay
//     stream) and every candidate takes its own Double-DQN step on it
//     (dqn_learn with its own target network, the same dqn.* settings),
//     incumbent first, then the challengers in slot order; every
//     target_sync_steps environment steps every candidate's target is
//     synced;
//   - every `interval_episodes` episodes, and after the final one, every
//     candidate is evaluated greedily from the same `eval_episodes` start
//     states (common random numbers), drawn once at init from the
//     grow-evaluation PRNG stream (the grow agent's, never the report's
//     evaluation stream, so choosing on it cannot flatter the report):
//       score(c) = eval mean(c) - cost_weight x arch_macs(c) / 1000
//     The best score becomes the incumbent (ties: fewer MACs, then the
//     current incumbent; a non-finite score never wins over a finite one).
//     A promotion transfers nothing: the promoted network keeps every
//     weight, its target and the replay memory, and epsilon-greedy's
//     epsilon goes on as it was, so there is no dip.
//   - then (not after the final evaluation) every challenger that did not
//     win is replaced by a new nominee; a dethroned incumbent stays on as
//     a challenger. A nominee names a configuration that is not racing on
//     (the configurations of the slots that stay and of the nominees
//     already drawn; a replaced challenger's configuration may be drawn
//     again and then starts over).
//
// Nomination:
//   learned (`race`): the learned controller of nasdqn/controller.h. Every
//     evaluated candidate's eval mean (the return, not the cost-adjusted
//     score) is fed to controller_update_score, in slot order, so C_best
//     and its z-scores stay in return units exactly as NAS-DQN's and the
//     cost weight acts once, in the promotion. The controller decays
//     epsilon_k once per score, K + 1 times per evaluation. A nominee is
//     controller_sample (C_best softmax, epsilon_k exploration), redrawn
//     while it names a racing configuration; after 16 draws the first
//     non-racing configuration in C_best order, else the lowest non-racing
//     index.
//   uniform (`random-race`, the control): uniform over the non-racing
//     configurations (the controller stream); nothing is fed back.
// Restart: a nominee starts from a fresh initialisation (the init stream),
//   then, with restart = distill (the default), takes the incumbent's
//   function: transfer_weights_preserve, then distillation onto the
//   incumbent's Q-values with the transfer configuration's distillation
//   settings (nasdqn/transfer.h); scratch keeps the fresh initialisation.
//   Its target starts as a copy of its online network.
//
// Start: the incumbent is the smallest configuration of the space by
// arch_macs (the lowest index on ties); the K challengers are nominated as
// above (the controller knows nothing yet: uniform draws), all K + 1 from
// fresh initialisations. With K = 0 over a one-configuration space the race
// trains bit for bit like the fixed agent of that configuration.
//
// Deployment (nasdqn/deploy.h): the incumbent after the final evaluation;
// deploy.best_evaluated and deploy.smallest_within pick among the final
// evaluation's candidates ordered by MACs, on their eval means, with the
// random policy's return from the same start states as the reference (the
// cost weight enters through the default, the incumbent, only).
//
// Memory: K + 1 candidates, each an online and a target network at the
// space's largest size, and the start states (the footprint's `race`
// line); with restart = distill and K > 0 Adam's two moment buffers
// (`distillation`). The race does not use the trainer's two-slot pool.
#pragma once

#include <cstdint>

#include "nasdqn/status.h"

namespace nasdqn {

// K at most 4: five candidates of the paper space's 4x128, online and
// target, are 1.9 MiB of networks, and every candidate adds one learner's
// work to every step.
constexpr std::uint32_t kMaxChallengers = 4;
constexpr std::uint32_t kMaxRaceCandidates = kMaxChallengers + 1;
constexpr std::uint32_t kMaxRaceEvalEpisodes = 256;
// Controller draws per nominee before the fallback order.
constexpr std::uint32_t kRaceNominationDraws = 16;

enum class RaceNomination : std::uint8_t {
  kLearned = 0,  // `race`: the learned controller
  kUniform = 1,  // `random-race`: uniform over the non-racing configurations
};
constexpr int kRaceNominationCount = 2;

enum class RaceRestart : std::uint8_t {
  kDistill = 0,  // preserve + distil the incumbent into the nominee
  kScratch = 1,  // the nominee's fresh initialisation as it is
};
constexpr int kRaceRestartCount = 2;

struct RaceConfig {
  // K, challengers beside the incumbent, 0..kMaxChallengers, and below the
  // search space's size (every candidate races its own configuration).
  // 3: four learners per step, on the paper's space on average (15,011
  // parameters) about 1.2 times the work of its largest network alone.
  std::uint32_t challengers = 3;
  // Episodes between evaluations, >= 1. 200: the paper's M, so that a race
  // and NAS-DQN decide equally often on the paper's 2000 episodes.
  std::uint32_t interval_episodes = 200;
  // Greedy episodes per candidate and evaluation, 1..kMaxRaceEvalEpisodes
  // (30, as grow's check).
  std::uint32_t eval_episodes = 30;
  RaceNomination nomination = RaceNomination::kLearned;
  RaceRestart restart = RaceRestart::kDistill;
};

// How the race scores a candidate: eval mean - cost_weight x MACs / 1000.
struct SelectConfig {
  // Return given up per 1,000 multiply-accumulates per action, finite and
  // >= 0 (0: the return alone decides).
  float cost_weight = 0.0f;
};

Status race_config_validate(const RaceConfig& config);
Status select_config_validate(const SelectConfig& config);

// "learned", "uniform"; "distill", "scratch".
const char* race_nomination_name(RaceNomination nomination);
const char* race_restart_name(RaceRestart restart);

// The agent's state, in the trainer (pointers into its storage block).
// Slot 0..candidates-1; the incumbent is one of them.
struct RaceState {
  float* eval_starts = nullptr;                   // eval_episodes x the plant's state (pendulum: theta, omega)
  float* online[kMaxRaceCandidates] = {};         // each at the space's max params
  float* target[kMaxRaceCandidates] = {};
  std::uint16_t config[kMaxRaceCandidates] = {};  // the slot's index into the space
  std::uint8_t candidates = 0;                    // K + 1
  std::uint8_t incumbent = 0;                     // the acting slot
  // The latest evaluation of each slot's present network (false after a
  // nominee took the slot, until the next evaluation).
  bool evaluated[kMaxRaceCandidates] = {};
  float eval_mean[kMaxRaceCandidates] = {};
  float eval_std[kMaxRaceCandidates] = {};
  float score[kMaxRaceCandidates] = {};
  float random_return = 0.0f;  // uniformly random actions, same start states
  std::uint32_t checks = 0;
  std::uint32_t promotions = 0;
  std::uint32_t nominations = 0;  // after the start's K
};

}  // namespace nasdqn
