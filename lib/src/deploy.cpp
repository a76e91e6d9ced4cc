#include "nasdqn/deploy.h"

#include "checks.h"

namespace nasdqn {

Status deploy_config_validate(const DeployConfig& c) {
  return check_in_range(c.smallest_within, 0.0f, 100.0f,
                        "deploy.smallest_within must be finite and in [0, 100] (percent; 0 = off)");
}

int deploy_pick(const DeployConfig& d, const float* evals, const bool* kept, int count, float random_return) {
  const bool within = d.smallest_within > 0.0f;
  if (!within && !d.best_evaluated) return -1;
  int best = -1;
  for (int k = 0; k < count; ++k) {
    if (kept[k] && (best < 0 || evals[k] > evals[best])) best = k;
  }
  if (best < 0 || !within) return best;
  const float gap = evals[best] - random_return;
  if (!(gap > 0.0f)) return best;
  const float threshold = evals[best] - d.smallest_within / 100.0f * gap;
  for (int k = 0; k < count; ++k) {
    if (kept[k] && evals[k] >= threshold) return k;
  }
  return best;
}

}  // namespace nasdqn
