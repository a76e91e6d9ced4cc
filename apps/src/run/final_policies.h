// The policy files a finished run writes under DIR/policies/ (formats in
// common/run_files.h): the network trained in the last interval, the
// networks grow kept per rung and race's final candidates, and the
// post-update network when the update after the final episode switched;
// each with the greedy evaluation that run.json reports (run/run_json.h).
// Reading them back is run/policy_file.h's.
#pragma once

#include <string>
#include <vector>

#include "nasdqn/policy.h"
#include "nasdqn/trainer.h"
#include "run/run_one.h"

namespace nasdqn_app {

// A network grow kept for one rung, with both its evaluations.
struct KeptPolicy {
  nasdqn::ArchConfig arch;
  float train_eval = 0.0f;      // the trainer's own (chose it)
  nasdqn::ReturnStats greedy;   // the report's
};

// The greedy evaluations of a finished run's policies.
struct FinalPolicies {
  nasdqn::ReturnStats trained;      // DIR/policies/<stem>.policy
  nasdqn::ArchConfig deployed;      // its shape
  bool final_switch = false;        // the update after the final episode switched
  nasdqn::ReturnStats post_update;  // its online network (final_switch only)
  std::vector<KeptPolicy> kept;     // grow: in rung order; race: final candidates
  nasdqn::ArchConfig final_arch;    // grow, race: the network the run ended with
  nasdqn::ReturnStats final_greedy;
  float random_return = 0.0f;       // grow, race: the trainer's random-policy return
};

// The network trained in the last interval as DIR/policies/<stem>.policy
// (written atomically) with its greedy evaluation; when the update after
// the final episode switched, the post-update online network too, as
// <stem>-post-update.policy (see run_files.h).
bool save_final_policy(const RunSpec& spec, const std::string& stem, const nasdqn::Trainer& t,
                       FinalPolicies* out, std::string* error);

}  // namespace nasdqn_app
