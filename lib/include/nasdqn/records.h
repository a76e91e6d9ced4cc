// What the trainer reports while it runs, through a caller-supplied sink.
// Plain fixed-size records: lib/ never formats text or allocates for them.
#pragma once

#include <cstdint>

#include "nasdqn/arch.h"
#include "nasdqn/controller.h"
#include "nasdqn/race.h"
#include "nasdqn/transfer.h"

namespace nasdqn {

struct EpisodeRecord {
  std::uint32_t episode = 0;       // 1-based
  float episode_return = 0.0f;     // G, sum of rewards in step order
  std::uint16_t arch_index = 0;    // configuration trained in this episode
  ArchConfig arch;
  std::uint32_t steps = 0;         // environment steps in this episode
  std::uint32_t updates = 0;       // minibatch updates in this episode
  float epsilon = 0.0f;            // epsilon-greedy value used in this episode
  // Mean over the episode's updates of each minibatch's mean Huber loss
  // (nasdqn::DqnLearnResult; the acting network's), 0 without updates.
  // Not part of hash_episode (nasdqn/golden.h): a diagnostic, added after
  // the golden hashes were fixed.
  float mean_loss = 0.0f;
};

// One architecture update (lines 19-31 of Algorithm 1).
struct DecisionRecord {
  std::uint32_t update = 0;          // k, 1-based
  std::uint32_t episode = 0;         // episode after which it ran
  std::uint16_t previous_index = 0;  // c_current
  float interval_score = 0.0f;       // S(c_current) = mean(R_interval)
  std::uint32_t interval_episodes = 0;
  bool score_updated = false;        // false for Random-NAS (step skipped)
  SampleTrace sample;                // eps_k, draws, C_best, z, P, chosen
  float epsilon_after = 0.0f;        // eps_{k+1}
  bool switched = false;             // c_new != c_current
  // Q drift of the transfer over the probe states: |Q_old - Q_new| after
  // the weight transfer, before any training on the new network.
  float q_drift_max = 0.0f;
  float q_drift_mean = 0.0f;
  // The transfer (switches only; the rest keep their defaults).
  TransferMode transfer_mode = TransferMode::kOverlap;
  bool transfer_exact = false;       // preserve computed Q_old exactly
  float q_drift_rel_rmse = 0.0f;     // sqrt(sum dQ^2 / sum Q_old^2), after the transfer
  float greedy_agreement = 0.0f;     // fraction of probes with Q_old's greedy action
  std::uint32_t distill_steps = 0;   // SGD steps of distillation
  float q_drift_max_after = 0.0f;    // the same after distillation (= before
  float q_drift_mean_after = 0.0f;   //   it when the mode does not distil)
  float q_drift_rel_rmse_after = 0.0f;
  float greedy_agreement_after = 0.0f;
  bool refused = false;              // the guard kept the old network
  std::uint32_t replay_before = 0;   // |D| before pruning
  std::uint32_t replay_after = 0;    // |D| after pruning
  // The grow agent's check (nasdqn/grow.h); zero for every other agent, and
  // hashed by hash_decision only when grow_check is set, so the other
  // agents' golden hashes did not move when these were added.
  bool grow_check = false;
  float eval_mean = 0.0f;            // e, greedy mean over the check's start states
  float eval_std = 0.0f;             // population std of those returns
  float rung_best = 0.0f;            // best_r after this check
  float improvement = 0.0f;          // best_r now - best_r `patience` checks ago
  float tolerance_return = 0.0f;     // tol x (bound - random), in return units
  float headroom = 0.0f;             // bound - best_r
  bool plateau = false;
  bool at_ceiling = false;
  bool helped = false;               // rung 0, or best_r beat the rung below by the tolerance
  bool grew = false;                 // grew one rung (switched is then set too)
  bool frozen = false;               // growth has stopped for good (after this check)
  // The race's evaluation (nasdqn/race.h); zero for every other agent, and
  // hashed only when race_check is set. Per candidate slot, in slot order.
  // For a race, previous_index is the incumbent before the evaluation,
  // sample.chosen the incumbent after it, switched = promoted, and sample
  // the first nomination draw's trace (C_best and its softmax after this
  // evaluation's scores; none after the final evaluation). distill_steps
  // sums the nominees' distillation steps, and the transfer fields are the
  // restart with the largest relative RMSE after distillation.
  bool race_check = false;
  std::uint8_t race_candidates = 0;                       // K + 1
  std::uint16_t race_config[kMaxRaceCandidates] = {};     // index into the space
  float race_eval_mean[kMaxRaceCandidates] = {};          // greedy mean, common start states
  float race_eval_std[kMaxRaceCandidates] = {};           // population std of those returns
  std::uint32_t race_macs[kMaxRaceCandidates] = {};       // arch_macs
  float race_score[kMaxRaceCandidates] = {};              // mean - cost_weight x MACs / 1000
  std::uint8_t race_chosen = 0;                           // the winning slot, the incumbent now
  bool promoted = false;                                  // the incumbent changed
  std::uint8_t race_nominated = 0;                        // slots given a new nominee
};

// Callbacks are optional (null = not called). `context` is passed through.
struct TrainerSink {
  void* context = nullptr;
  void (*on_episode)(void* context, const EpisodeRecord& record) = nullptr;
  void (*on_decision)(void* context, const DecisionRecord& record) = nullptr;
  // Bracket every architecture update (controller, build, transfer,
  // distillation, prune), so a host can time what an update costs.
  void (*on_switch_begin)(void* context) = nullptr;
  void (*on_switch_end)(void* context) = nullptr;
};

}  // namespace nasdqn
