// Architecture controllers (paper, section 2.3.2 and the baselines of 2.5).
//
// One small interface for all three kinds: controller_sample() picks the next
// configuration (an index into the search space), controller_update_score()
// feeds back the mean return of the interval just finished.
//
// Learned (NAS-DQN): with probability eps_k a uniform draw over the space,
//   otherwise a softmax over the z-scored scores of C_best:
//     z(c) = (S(c) - mean) / (std + eps),   P(c) = exp(z(c)/tau) / sum exp(z/tau)
//   with eps_{k+1} = max(eps_min, rho * eps_k) after every score update.
//   C_best is empty before the first update, and then the draw is uniform.
// Random-NAS: uniform over the whole space every time; never scored.
// Fixed: always the same configuration.
#pragma once

#include <cstdint>

#include "nasdqn/rng.h"
#include "nasdqn/search_space.h"
#include "nasdqn/status.h"

namespace nasdqn {

constexpr std::uint32_t kMaxTopK = 16;

enum class ControllerKind : std::uint8_t { kLearned = 0, kRandom = 1, kFixed = 2 };
constexpr int kControllerKindCount = 3;

// How a configuration evaluated more than once is scored.
//   kLatest: the mean return of its most recent interval (default). Training
//     is non-stationary -- the agent keeps learning, weights carry over,
//     epsilon decays -- so an old interval says little about what the
//     configuration does now; the latest one is the freshest evidence, and
//     it lets a configuration that degrades drop out of C_best.
//   kMean: the mean over all its intervals (penalises configurations first
//     tried while the agent was still untrained).
//   kBest: its best interval ever (optimistic; never forgets a lucky run).
enum class ScoreRule : std::uint8_t { kLatest = 0, kMean = 1, kBest = 2 };
constexpr int kScoreRuleCount = 3;

// "latest", "mean", "best".
const char* score_rule_name(ScoreRule rule);

struct ControllerConfig {
  float epsilon_start = 1.0f;   // eps_0, [0, 1]
  float epsilon_decay = 0.95f;  // rho, (0, 1]
  float epsilon_min = 0.1f;     // floor, [0, eps_0]
  float temperature = 1.5f;     // tau, > 0
  float zscore_epsilon = 1e-8f; // eps in the z-score denominator, >= 0
  std::uint32_t top_k = 5;      // capacity of C_best, 1..kMaxTopK
  ScoreRule score_rule = ScoreRule::kLatest;
};

Status controller_config_validate(const ControllerConfig& config);

// Per-configuration record of every score received.
struct ScoreEntry {
  std::uint32_t evaluations = 0;
  float latest = 0.0f;
  float sum = 0.0f;   // sequential sum in evaluation order (for kMean)
  float best = 0.0f;
};

// What one sampling decision saw and did; copied into the decision record.
struct SampleTrace {
  float epsilon = 0.0f;      // eps_k used for this draw
  float explore_draw = 0.0f; // u ~ U[0,1); explores when u < eps_k (learned)
  bool explored = false;     // uniform draw (also when C_best was empty)
  float choice_draw = 0.0f;  // second uniform draw (softmax roulette), if any
  std::uint32_t best_count = 0;
  std::uint16_t best_index[kMaxTopK] = {};
  float best_score[kMaxTopK] = {};
  float best_z[kMaxTopK] = {};
  float best_prob[kMaxTopK] = {};
  std::uint16_t chosen = 0;
};

struct Controller {
  ControllerKind kind = ControllerKind::kLearned;
  ControllerConfig config;
  std::uint16_t space_size = 0;
  std::uint16_t fixed_index = 0;
  float epsilon = 1.0f;          // eps_k
  std::uint32_t score_updates = 0;  // calls of controller_update_score
  ScoreEntry scores[kMaxSearchSpace];
  // C_best: the top_k configurations by their rule-aggregated score, best
  // first; ties go to the lower search-space index.
  std::uint32_t best_count = 0;
  std::uint16_t best_index[kMaxTopK] = {};
  float best_score[kMaxTopK] = {};
};

Status controller_init(Controller* controller, ControllerKind kind, const ControllerConfig& config,
                       std::uint16_t space_size, std::uint16_t fixed_index);

// Picks the next configuration. `trace` (may be null) receives the details.
std::uint16_t controller_sample(Controller& controller, Rng& rng, SampleTrace* trace);

// Records S(c) for configuration `index`, rebuilds C_best and decays eps_k.
// The trainer never calls it for Random-NAS.
void controller_update_score(Controller& controller, std::uint16_t index, float score);

// The aggregated score of an entry under the controller's rule.
float controller_rule_score(const Controller& controller, std::uint16_t index);

}  // namespace nasdqn
