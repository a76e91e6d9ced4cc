// The networks a grow run kept, as its run.json lists them (run_files.h),
// and the deployment rule of nasdqn/deploy.h applied to them after the run:
// `nasdqn export --smallest-within X` picks what `--set
// deploy.smallest_within=X` would have deployed, without training again.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/arch.h"

namespace nasdqn_app {

struct KeptPolicies {
  std::vector<nasdqn::ArchConfig> archs;  // smallest first
  std::vector<float> train_evals;         // the trainer's evaluation of each
  float random_return = 0.0f;             // the random policy from the same start states
};

// Reads DIR/runs/<stem>-run.json. false with a one-line *error when the run
// is not a finished grow run or its lists disagree.
bool read_kept_policies(const std::string& dir, const std::string& stem, KeptPolicies* out, std::string* error);

// Index into `kept` of the network deploy.smallest_within = X picks.
int pick_smallest_within(const KeptPolicies& kept, float x_percent);

}  // namespace nasdqn_app
