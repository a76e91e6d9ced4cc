// The policy files of a finished run (final_policies.h): each blob is
// loaded back before it is evaluated, so the evaluation is the file's.
#include "run/final_policies.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/run_files.h"
#include "host/host.h"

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
  nasdqn::Rng rng = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  if (s.ok()) s = nasdqn::policy_evaluate(policy, spec.config.plant, rng, nasdqn::kEvaluationEpisodes, greedy);
  if (!s.ok()) {
    *error = "final policy of " + stem + ": " + s.message;
    return false;
  }
  return true;
}

// A race's final candidates, smallest first (by arch_macs, then slot), as
// kept policies: each with the final evaluation that ranked it and the
// report's evaluation, so that any deployment rule (and the return-cost
// trade-off of every candidate) can be read off the run afterwards.
bool save_race_candidates(const RunSpec& spec, const std::string& stem, const nasdqn::Trainer& t,
                          FinalPolicies* out, std::string* error) {
  std::string blob;
  out->random_return = t.race.random_return;
  const int incumbent = t.race.incumbent;
  out->final_arch = t.space.configs[t.race.config[incumbent]];
  if (!policy_blob_and_greedy(spec, stem, nasdqn::MlpView{out->final_arch, t.race.online[incumbent]}, &blob,
                              &out->final_greedy, error)) {
    return false;
  }
  std::vector<int> order;
  for (int k = 0; k < t.race.candidates; ++k) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&t](int a, int b) {
    return nasdqn::arch_macs(t.space.configs[t.race.config[a]]) < nasdqn::arch_macs(t.space.configs[t.race.config[b]]);
  });
  for (const int slot : order) {
    KeptPolicy k;
    k.arch = t.space.configs[t.race.config[slot]];
    k.train_eval = t.race.eval_mean[slot];
    const unsigned position = static_cast<unsigned>(out->kept.size());
    if (!policy_blob_and_greedy(spec, stem, nasdqn::MlpView{k.arch, t.race.online[slot]}, &blob, &k.greedy, error) ||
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
  if (t.config.agent == nasdqn::AgentKind::kGrow) {
    out->random_return = t.grow.random_return;
    out->final_arch = t.online.arch;
    if (!policy_blob_and_greedy(spec, stem, t.online, &blob, &out->final_greedy, error)) return false;
    for (std::uint16_t r = 0; r < t.space.size; ++r) {
      if (!t.grow.snapshot_kept[r]) continue;
      KeptPolicy k;
      k.arch = t.space.configs[r];
      k.train_eval = t.grow.snapshot_eval[r];
      const nasdqn::MlpView net{k.arch, t.grow.snapshots[r]};
      const unsigned position = static_cast<unsigned>(out->kept.size());  // its place in run.json's lists
      if (!policy_blob_and_greedy(spec, stem, net, &blob, &k.greedy, error) ||
          !nasdqn_host::write_file_atomic(kept_policy_path(spec.out_dir, stem, position), blob, error)) {
        return false;
      }
      out->kept.push_back(k);
    }
  }
  if (t.config.agent == nasdqn::AgentKind::kRace && !save_race_candidates(spec, stem, t, out, error)) return false;
  out->final_switch = t.deploy_previous;
  if (!t.deploy_previous) return true;
  return policy_blob_and_greedy(spec, stem, t.online, &blob, &out->post_update, error) &&
         nasdqn_host::write_file_atomic(post_update_policy_path(spec.out_dir, stem), blob, error);
}

}  // namespace nasdqn_app
