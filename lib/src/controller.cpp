#include "nasdqn/controller.h"

#include "checks.h"
#include "epsilon.h"
#include "nasdqn/dmath.h"

namespace nasdqn {

const char* score_rule_name(ScoreRule rule) {
  switch (rule) {
    case ScoreRule::kLatest: return "latest";
    case ScoreRule::kMean: return "mean";
    case ScoreRule::kBest: return "best";
  }
  return "latest";
}

Status controller_config_validate(const ControllerConfig& c) {
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_start, 0.0f, 1.0f, "controller.epsilon_start must be in [0, 1]"));
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_decay, 0.0f, 1.0f, "controller.epsilon_decay must be in [0, 1]"));
  if (!(c.epsilon_decay > 0.0f)) {
    return make_error(StatusCode::kInvalidArgument, "controller.epsilon_decay must be > 0");
  }
  NASDQN_RETURN_IF_ERROR(check_in_range(c.epsilon_min, 0.0f, 1.0f, "controller.epsilon_min must be in [0, 1]"));
  if (c.epsilon_min > c.epsilon_start) {
    return make_error(StatusCode::kInvalidArgument, "controller.epsilon_min must be <= controller.epsilon_start");
  }
  NASDQN_RETURN_IF_ERROR(check_positive(c.temperature, "controller.temperature (tau) must be finite and > 0"));
  NASDQN_RETURN_IF_ERROR(check_non_negative(c.zscore_epsilon, "controller.zscore_epsilon must be finite and >= 0"));
  if (c.top_k < 1u || c.top_k > kMaxTopK) {
    return make_error(StatusCode::kInvalidArgument, "controller.top_k must be in 1..16");
  }
  if (static_cast<int>(c.score_rule) >= kScoreRuleCount) {
    return make_error(StatusCode::kInvalidArgument, "controller.score_rule must be latest, mean or best");
  }
  return ok_status();
}

Status controller_init(Controller* ctl, ControllerKind kind, const ControllerConfig& config,
                       std::uint16_t space_size, std::uint16_t fixed_index) {
  NASDQN_RETURN_IF_ERROR(controller_config_validate(config));
  if (space_size == 0u || space_size > kMaxSearchSpace) {
    return make_error(StatusCode::kInvalidArgument, "controller search space size must be in 1..64");
  }
  if (static_cast<int>(kind) >= kControllerKindCount) {
    return make_error(StatusCode::kInvalidArgument, "controller kind must be learned, random or fixed");
  }
  if (fixed_index >= space_size) {
    return make_error(StatusCode::kInvalidArgument, "controller fixed index is outside the search space");
  }
  *ctl = Controller{};
  ctl->kind = kind;
  ctl->config = config;
  ctl->space_size = space_size;
  ctl->fixed_index = fixed_index;
  ctl->epsilon = config.epsilon_start;
  return ok_status();
}

float controller_rule_score(const Controller& ctl, std::uint16_t index) {
  const ScoreEntry& e = ctl.scores[index];
  switch (ctl.config.score_rule) {
    case ScoreRule::kLatest: return e.latest;
    case ScoreRule::kMean: return e.sum / static_cast<float>(e.evaluations);
    case ScoreRule::kBest: return e.best;
  }
  return e.latest;
}

namespace {

// Rebuilds C_best as the top_k evaluated configurations, best first, ties to
// the lower index, non-finite scores left out. A selection over at most 64 entries: cheap, and exactly
// reproducible (no sort whose tie order depends on the library).
void rebuild_best(Controller& ctl) {
  bool taken[kMaxSearchSpace] = {};
  ctl.best_count = 0;
  while (ctl.best_count < ctl.config.top_k) {
    int pick = -1;
    float pick_score = 0.0f;
    for (std::uint16_t k = 0; k < ctl.space_size; ++k) {
      if (taken[k] || ctl.scores[k].evaluations == 0u) continue;
      const float s = controller_rule_score(ctl, k);
      // A non-finite score (a diverged network's NaN return) never enters
      // C_best: it would poison the z-scores of every other entry.
      if (!is_finite(s)) continue;
      if (pick < 0 || s > pick_score) {
        pick = k;
        pick_score = s;
      }
    }
    if (pick < 0) break;
    taken[pick] = true;
    ctl.best_index[ctl.best_count] = static_cast<std::uint16_t>(pick);
    ctl.best_score[ctl.best_count] = pick_score;
    ctl.best_count += 1u;
  }
}

// z-scores and softmax probabilities of C_best (written into the trace).
void softmax_of_best(const Controller& ctl, SampleTrace& tr) {
  const std::uint32_t n = ctl.best_count;
  const float count = static_cast<float>(n);
  float sum = 0.0f;
  for (std::uint32_t k = 0; k < n; ++k) sum = sum + ctl.best_score[k];
  const float mean = sum / count;
  float sq = 0.0f;
  for (std::uint32_t k = 0; k < n; ++k) {
    const float d = ctl.best_score[k] - mean;
    sq = sq + d * d;
  }
  // Population standard deviation (the z-score of the buffer itself).
  const float stddev = dmath::sqrt(sq / count);
  const float denom = stddev + ctl.config.zscore_epsilon;
  float weight_sum = 0.0f;
  float weights[kMaxTopK];
  for (std::uint32_t k = 0; k < n; ++k) {
    // With a single entry, or all scores equal, stddev is 0; the z-score is
    // then 0/eps = 0 and the softmax uniform. With zscore_epsilon = 0 that
    // would be 0/0, so a zero denominator is treated as "all z = 0".
    const float z = denom > 0.0f ? (ctl.best_score[k] - mean) / denom : 0.0f;
    tr.best_z[k] = z;
    weights[k] = dmath::exp(z / ctl.config.temperature);
    weight_sum = weight_sum + weights[k];
  }
  for (std::uint32_t k = 0; k < n; ++k) tr.best_prob[k] = weights[k] / weight_sum;
}

// Roulette over the cumulative probabilities in C_best order.
std::uint16_t sample_softmax(const Controller& ctl, Rng& rng, SampleTrace& tr) {
  const std::uint32_t n = ctl.best_count;
  const float v = rng_uniform01(rng);
  tr.choice_draw = v;
  float cumulative = 0.0f;
  for (std::uint32_t k = 0; k < n; ++k) {
    cumulative = cumulative + tr.best_prob[k];
    if (v < cumulative) return ctl.best_index[k];
  }
  return ctl.best_index[n - 1];  // v above a cumulative sum rounded below 1
}

}  // namespace

std::uint16_t controller_sample(Controller& ctl, Rng& rng, SampleTrace* trace) {
  SampleTrace local;
  SampleTrace& tr = trace != nullptr ? *trace : local;
  tr = SampleTrace{};
  tr.epsilon = ctl.epsilon;
  tr.best_count = ctl.best_count;
  for (std::uint32_t k = 0; k < ctl.best_count; ++k) {
    tr.best_index[k] = ctl.best_index[k];
    tr.best_score[k] = ctl.best_score[k];
  }

  std::uint16_t chosen = ctl.fixed_index;
  switch (ctl.kind) {
    case ControllerKind::kFixed:
      break;
    case ControllerKind::kRandom:
      tr.explored = true;
      tr.epsilon = 1.0f;
      chosen = static_cast<std::uint16_t>(rng_below(rng, ctl.space_size));
      break;
    case ControllerKind::kLearned: {
      // P over C_best is computed (and recorded) even when this draw then
      // explores: the decision record shows what exploiting would have done.
      if (ctl.best_count > 0u) softmax_of_best(ctl, tr);
      tr.explore_draw = rng_uniform01(rng);
      if (ctl.best_count == 0u || tr.explore_draw < ctl.epsilon) {
        tr.explored = true;
        chosen = static_cast<std::uint16_t>(rng_below(rng, ctl.space_size));
      } else {
        chosen = sample_softmax(ctl, rng, tr);
      }
      break;
    }
  }
  tr.chosen = chosen;
  return chosen;
}

void controller_update_score(Controller& ctl, std::uint16_t index, float score) {
  ctl.score_updates += 1u;
  if (ctl.kind != ControllerKind::kLearned) return;
  ScoreEntry& e = ctl.scores[index];
  e.best = (e.evaluations == 0u || score > e.best) ? score : e.best;
  e.latest = score;
  e.sum = e.sum + score;
  e.evaluations += 1u;
  rebuild_best(ctl);
  ctl.epsilon = decay_epsilon(ctl.epsilon, ctl.config.epsilon_decay, ctl.config.epsilon_min);
}

}  // namespace nasdqn
