// The policy files of a finished run (final_policies.h): each blob is
// loaded back before it is evaluated, so the evaluation is the file's.
#include "run/final_policies.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/run_files.h"
#include "host/host.h"
#include "run/plant_pipe.h"

namespace nasdqn_app {
namespace {

// `net` as a policy blob in `blob`, and its greedy evaluation: the policy
// is loaded back from the blob, so the numbers are those of the file
// `nasdqn evaluate` reads.
bool policy_blob_and_greedy(const RunSpec& spec, const std::string& stem, const nasdqn::MlpView& net,
                            std::string* blob, nasdqn::ReturnStats* greedy, std::string* error) {
  blob->assign(nasdqn::policy_blob_size(net.arch), '\0');
  std::size_t written = 0;
  nasdqn::Status s = nasdqn::policy_blob_save(net, reinterpret_cast<std::uint8_t*>(&(*blob)[0]), blob->size(), &written,
                                              spec.config.plant);
  std::vector<float> storage(nasdqn::policy_storage_bytes(net.arch) / sizeof(float));
  nasdqn::Policy policy;
  if (s.ok()) {
    s = nasdqn::policy_init_from_blob(&policy, reinterpret_cast<const std::uint8_t*>(blob->data()), blob->size(),
                                      storage.data(), storage.size() * sizeof(float));
  }
  if (s.ok() && spec.pipe != nullptr) {
    // A plant outside the library evaluates the policy itself, over the pipe.
    if (pipe_evaluate(*spec.pipe, policy, nasdqn::kEvaluationEpisodes, greedy)) return true;
    *error = "final policy of " + stem + ": " + spec.pipe->error;
    return false;
  }
  nasdqn::Rng rng = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  if (s.ok()) s = nasdqn::policy_evaluate(policy, spec.config.plant, rng, nasdqn::kEvaluationEpisodes, greedy);
  if (!s.ok()) {
    *error = "final policy of " + stem + ": " + s.message;
    return false;
  }
  return true;
}

// The networks the agent kept (grow: one per rung, in rung order; a race:
// its final candidates), smallest first (by arch_macs, then the agent's
// order), as kept policies: each with the trainer's evaluation that chose
// or ranked it and the report's, so that any deployment rule (and the
// return-cost trade-off of every one) can be read off the run afterwards.
// Beside them the network the run ended with.
bool save_kept_policies(const RunSpec& spec, const std::string& stem, const nasdqn::Trainer& t,
                        FinalPolicies* out, std::string* error) {
  const std::uint32_t count = nasdqn::trainer_candidate_count(t);
  if (count == 0u) return true;
  std::string blob;
  out->random_return = nasdqn::trainer_random_return(t);
  out->final_arch = t.online.arch;
  if (!policy_blob_and_greedy(spec, stem, t.online, &blob, &out->final_greedy, error)) return false;
  std::vector<nasdqn::TrainerCandidate> kept;
  for (std::uint32_t k = 0; k < count; ++k) kept.push_back(nasdqn::trainer_candidate(t, k));
  std::stable_sort(kept.begin(), kept.end(), [](const nasdqn::TrainerCandidate& a, const nasdqn::TrainerCandidate& b) {
    return nasdqn::arch_macs(a.network.arch) < nasdqn::arch_macs(b.network.arch);
  });
  for (const nasdqn::TrainerCandidate& c : kept) {
    KeptPolicy k;
    k.arch = c.network.arch;
    k.train_eval = c.evaluation;
    const unsigned position = static_cast<unsigned>(out->kept.size());  // its place in run.json's lists
    if (!policy_blob_and_greedy(spec, stem, c.network, &blob, &k.greedy, error) ||
        !nasdqn_host::write_file_atomic(kept_policy_path(spec.out_dir, stem, position), blob, error)) {
      return false;
    }
    out->kept.push_back(k);
  }
  return true;
}

}  // namespace

bool save_final_policy(const RunSpec& spec, const std::string& stem, const nasdqn::Trainer& t,
                       FinalPolicies* out, std::string* error) {
  std::string blob;
  const nasdqn::MlpView deployed = nasdqn::trainer_trained_network(t);
  out->deployed = deployed.arch;
  if (!policy_blob_and_greedy(spec, stem, deployed, &blob, &out->trained, error) ||
      !nasdqn_host::make_dirs(spec.out_dir + "/policies", error) ||
      !nasdqn_host::write_file_atomic(policy_path(spec.out_dir, stem), blob, error)) {
    return false;
  }
  if (!save_kept_policies(spec, stem, t, out, error)) return false;
  out->final_switch = t.deploy_previous;
  if (!t.deploy_previous) return true;
  return policy_blob_and_greedy(spec, stem, t.online, &blob, &out->post_update, error) &&
         nasdqn_host::write_file_atomic(post_update_policy_path(spec.out_dir, stem), blob, error);
}

}  // namespace nasdqn_app
