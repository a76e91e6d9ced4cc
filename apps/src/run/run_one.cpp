#include "run/run_one.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "run/agents.h"
#include "host/host.h"
#include "report/json_mini.h"
#include "nasdqn/checkpoint.h"
#include "run/owned_trainer.h"
#include "nasdqn/policy.h"
#include "run/run_files.h"
#include "cli/text_parse.h"

namespace nasdqn_app {
namespace {

std::string list_join(const float* v, std::uint32_t n) {
  std::string s;
  for (std::uint32_t k = 0; k < n; ++k) s += (k ? ";" : "") + format_float(v[k]);
  return s;
}

// Everything the sink callbacks need, with per-episode timing.
struct RunSink {
  const nasdqn::Trainer* trainer = nullptr;
  // The first failed row write, e.g. "write failed on D/runs/x.csv: No
  // space left on device"; the run loop stops at it before another
  // checkpoint can claim rows that never reached the file.
  std::string error;
  nasdqn_host::OutputFile* episodes = nullptr;
  nasdqn_host::OutputFile* decisions = nullptr;
  RunProgress* progress = nullptr;
  double episode_started = 0;
  double switch_started = 0;
  double switch_seconds = 0;
};

void on_episode(void* ctx, const nasdqn::EpisodeRecord& r) {
  RunSink& s = *static_cast<RunSink*>(ctx);
  const double now = nasdqn_host::monotonic_seconds();
  const double wall_ms = (now - s.episode_started) * 1000.0;
  s.episode_started = now;
  s.episodes->print(nullptr, "%u,%s,%u,%u,%s,%s,%u,%s,%.3f\n", r.episode, format_float(r.episode_return).c_str(),
               r.arch.layers, r.arch.units, nasdqn::activation_name(r.arch.activation),
               format_float(r.epsilon).c_str(), r.steps, format_float(r.mean_loss).c_str(), wall_ms);
  // One row, one write(2): a kill leaves whole rows and at most one torn
  // last line, which resume drops.
  if (!s.episodes->flush(s.error.empty() ? &s.error : nullptr)) return;
  if (s.progress != nullptr) {
    s.progress->episodes_done.store(r.episode);
    s.progress->steps_done.store(s.trainer->total_steps);
  }
}

void on_decision(void* ctx, const nasdqn::DecisionRecord& r) {
  RunSink& s = *static_cast<RunSink*>(ctx);
  const nasdqn::SearchSpace& space = s.trainer->space;
  const nasdqn::SampleTrace& t = r.sample;
  std::string names;
  for (std::uint32_t k = 0; k < t.best_count; ++k) names += (k ? ";" : "") + arch_label(space.configs[t.best_index[k]]);
  s.decisions->print(nullptr, "%u,%u,%s,%s,%d,%s,%s,%d,%s,%s,%s,%s,%s,%s,%d,%s,%s,%s,%u,%u,", r.update, r.episode,
               arch_label(space.configs[r.previous_index]).c_str(), format_float(r.interval_score).c_str(),
               r.score_updated ? 1 : 0, format_float(t.epsilon).c_str(), format_float(t.explore_draw).c_str(),
               t.explored ? 1 : 0, format_float(t.choice_draw).c_str(), names.c_str(),
               list_join(t.best_score, t.best_count).c_str(), list_join(t.best_z, t.best_count).c_str(),
               list_join(t.best_prob, t.best_count).c_str(), arch_label(space.configs[t.chosen]).c_str(),
               r.switched ? 1 : 0, format_float(r.epsilon_after).c_str(), format_float(r.q_drift_max).c_str(),
               format_float(r.q_drift_mean).c_str(), r.replay_before, r.replay_after);
  s.decisions->print(nullptr, "%s,%d,%s,%s,%u,%s,%s,%s,%s,%d,", nasdqn::transfer_mode_name(r.transfer_mode),
               r.transfer_exact ? 1 : 0, format_float(r.q_drift_rel_rmse).c_str(),
               format_float(r.greedy_agreement).c_str(), r.distill_steps, format_float(r.q_drift_max_after).c_str(),
               format_float(r.q_drift_mean_after).c_str(), format_float(r.q_drift_rel_rmse_after).c_str(),
               format_float(r.greedy_agreement_after).c_str(), r.refused ? 1 : 0);
  s.decisions->print(nullptr, "%d,%s,%s,%s,%s,%s,%s,%d,%d,%d,%d,%d,", r.grow_check ? 1 : 0,
               format_float(r.eval_mean).c_str(), format_float(r.eval_std).c_str(), format_float(r.rung_best).c_str(),
               format_float(r.improvement).c_str(), format_float(r.tolerance_return).c_str(),
               format_float(r.headroom).c_str(), r.plateau ? 1 : 0, r.at_ceiling ? 1 : 0, r.helped ? 1 : 0,
               r.grew ? 1 : 0, r.frozen ? 1 : 0);
  std::string candidates, macs;
  for (std::uint32_t k = 0; k < r.race_candidates; ++k) {
    candidates += (k ? ";" : "") + arch_label(space.configs[r.race_config[k]]);
    macs += (k ? ";" : "") + std::to_string(r.race_macs[k]);
  }
  s.decisions->print(nullptr, "%d,%s,%s,%s,%s,%s,%d\n", r.race_check ? 1 : 0, candidates.c_str(),
               list_join(r.race_eval_mean, r.race_candidates).c_str(),
               list_join(r.race_eval_std, r.race_candidates).c_str(), macs.c_str(),
               list_join(r.race_score, r.race_candidates).c_str(), r.promoted ? 1 : 0);
  if (!s.decisions->flush(s.error.empty() ? &s.error : nullptr)) return;
  if (s.progress != nullptr) s.progress->arch_index.store(t.chosen);
}

void on_switch_begin(void* ctx) {
  static_cast<RunSink*>(ctx)->switch_started = nasdqn_host::monotonic_seconds();
}

void on_switch_end(void* ctx) {
  RunSink& s = *static_cast<RunSink*>(ctx);
  s.switch_seconds += nasdqn_host::monotonic_seconds() - s.switch_started;
}

// A fresh CSV with its header already written through to the file: a run
// killed before its first decision row still leaves a well-formed file.
bool open_for_write(nasdqn_host::OutputFile* f, const std::string& path, const char* header, std::string* error) {
  return f->open(path, nasdqn_host::OutputFile::Mode::kTruncate, error) && f->print(error, "%s\n", header) &&
         f->flush(error);
}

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

std::string kept_list(const std::vector<KeptPolicy>& kept, std::string (*field)(const KeptPolicy&)) {
  std::string out;
  for (std::size_t k = 0; k < kept.size(); ++k) out += (k ? ";" : "") + field(kept[k]);
  return out;
}

// The grow and race members of run.json (see run_files.h).
std::string kept_json(const FinalPolicies& p) {
  if (p.kept.empty()) return "";
  return ", \"kept_archs\": \"" + kept_list(p.kept, [](const KeptPolicy& k) { return arch_label(k.arch); }) +
         "\", \"kept_macs\": \"" +
         kept_list(p.kept, [](const KeptPolicy& k) { return std::to_string(nasdqn::arch_macs(k.arch)); }) +
         "\", \"kept_train_evals\": \"" + kept_list(p.kept, [](const KeptPolicy& k) { return format_float(k.train_eval); }) +
         "\", \"kept_greedy_means\": \"" +
         kept_list(p.kept, [](const KeptPolicy& k) { return format_float(k.greedy.mean); }) +
         "\", \"grow_random_return\": " + format_float(p.random_return) + ", \"final_arch\": \"" +
         arch_label(p.final_arch) + "\", \"greedy_mean_final\": " + format_float(p.final_greedy.mean);
}

// `policies` (finished runs only, else null) adds greedy_mean and
// greedy_std, and final_switch with greedy_mean_post_update.
std::string run_json(const RunSpec& spec, const nasdqn::Trainer& t, const RunResult& r,
                     const FinalPolicies* policies) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "{\"agent\": \"%s\", \"seed\": %llu, \"episodes_planned\": %u, \"episodes_done\": %u, "
                "\"interval\": %u, \"finished\": %s, \"train_seconds\": %.6f, \"switch_seconds\": %.6f, "
                "\"switches\": %u, \"total_steps\": %llu, \"total_updates\": %llu, "
                "\"private_rss_early_episode\": %u, \"private_rss_mib_early\": %.3f, \"private_rss_mib_end\": %.3f",
                spec.agent.c_str(), static_cast<unsigned long long>(spec.seed), spec.config.total_episodes,
                t.episodes_done, nasdqn::trainer_interval_episodes(spec.config),
                nasdqn::trainer_finished(t) ? "true" : "false",
                r.train_seconds, r.switch_seconds, r.switches, static_cast<unsigned long long>(t.total_steps),
                static_cast<unsigned long long>(t.total_updates), kRssEarlyEpisode, r.rss_mib_early, r.rss_mib_end);
  std::string json = buf;
  if (policies != nullptr) {
    json += ", \"greedy_mean\": " + format_float(policies->trained.mean) +
            ", \"greedy_std\": " + format_float(nasdqn::return_stats_std(policies->trained)) +
            ", \"final_switch\": " + (policies->final_switch ? "true" : "false") + ", \"deployed_arch\": \"" +
            arch_label(policies->deployed) + "\", \"deployed_macs\": " +
            std::to_string(nasdqn::arch_macs(policies->deployed));
    if (policies->final_switch) {
      json += ", \"greedy_mean_post_update\": " + format_float(policies->post_update.mean) +
              ", \"greedy_std_post_update\": " + format_float(nasdqn::return_stats_std(policies->post_update));
    }
    json += kept_json(*policies);
  }
  if (nasdqn::trainer_diverged(t)) {
    json += ", \"diverged\": true, \"diverged_episode\": " + std::to_string(t.divergence.episode) +
            ", \"diverged_what\": \"" + nasdqn::divergence_kind_text(t.divergence.kind) + "\"";
  }
  return json + "}\n";
}

// `net` as a policy blob in `blob`, and its greedy evaluation: the policy
// is loaded back from the blob, so the numbers are those of the file
// `nasdqn evaluate` reads.
bool policy_blob_and_greedy(const RunSpec& spec, const std::string& stem, const nasdqn::MlpView& net,
                            std::string* blob, nasdqn::ReturnStats* greedy, std::string* error) {
  blob->assign(nasdqn::policy_blob_size(net.arch), '\0');
  std::size_t written = 0;
  nasdqn::Status s = nasdqn::policy_blob_save(net, reinterpret_cast<std::uint8_t*>(&(*blob)[0]), blob->size(), &written);
  std::vector<float> storage(nasdqn::policy_storage_bytes(net.arch) / sizeof(float));
  nasdqn::Policy policy;
  if (s.ok()) {
    s = nasdqn::policy_init_from_blob(&policy, reinterpret_cast<const std::uint8_t*>(blob->data()), blob->size(),
                                      storage.data(), storage.size() * sizeof(float));
  }
  nasdqn::Rng rng = nasdqn::rng_for_stream(nasdqn::kEvaluationSeed, nasdqn::RngStream::kEvaluation);
  if (s.ok()) s = nasdqn::policy_evaluate(policy, spec.config.env, rng, nasdqn::kEvaluationEpisodes, greedy);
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

// The network trained in the last interval as DIR/policies/<stem>.policy
// (written atomically) with its greedy evaluation; when the update after
// the final episode switched, the post-update online network too, as
// <stem>-post-update.policy (see run_files.h).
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

}  // namespace

bool run_outputs_exist(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  const std::string stem = run_stem(agent, static_cast<unsigned>(seed));
  return nasdqn_host::path_exists(episodes_csv_path(out_dir, stem)) ||
         nasdqn_host::path_exists(decisions_csv_path(out_dir, stem)) ||
         nasdqn_host::path_exists(run_json_path(out_dir, stem)) ||
         nasdqn_host::path_exists(checkpoint_path(out_dir, agent, seed));
}

std::string checkpoint_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  return out_dir + "/checkpoints/" + run_stem(agent, static_cast<unsigned>(seed)) + ".ckpt";
}

std::string run_lock_path(const std::string& out_dir, const std::string& agent, std::uint64_t seed) {
  return out_dir + "/checkpoints/" + run_stem(agent, static_cast<unsigned>(seed)) + ".lock";
}

bool lock_run(const std::string& out_dir, const std::string& agent, std::uint64_t seed,
              nasdqn_host::FileLock* lock, std::string* error) {
  const std::string path = run_lock_path(out_dir, agent, seed);
  std::string holder;
  switch (lock->acquire(path, &holder, error)) {
    case nasdqn_host::FileLock::Result::kLocked:
      return true;
    case nasdqn_host::FileLock::Result::kBusy:
      *error = run_stem(agent, static_cast<unsigned>(seed)) + " is being run by " + holder + " (lock " + path +
               "); not starting it twice";
      return false;
    case nasdqn_host::FileLock::Result::kFailed:
      break;
  }
  return false;
}

namespace {

// What a run's JSON says: whether the run finished, and the seconds spent
// so far. A missing or unparsable file says "not finished" (a run killed
// before its first run.json; resume then starts from the checkpoint); a
// file that exists but cannot be read is an error, not a guess.
struct RunJsonState {
  bool finished = false;
  double train_seconds = 0;
  double switch_seconds = 0;
};
bool read_run_json_state(const std::string& path, RunJsonState* state, std::string* error) {
  *state = RunJsonState();
  std::string text;
  const nasdqn_host::ReadResult read = nasdqn_host::read_file(path, &text, error);
  if (read == nasdqn_host::ReadResult::kFailed) return false;
  JsonValue v;
  std::string ignored;
  if (read == nasdqn_host::ReadResult::kMissing || !parse_json(text, &v, &ignored)) return true;
  json_member_number(v, "train_seconds", &state->train_seconds);
  json_member_number(v, "switch_seconds", &state->switch_seconds);
  const JsonValue* finished = json_member(v, "finished");
  state->finished = finished != nullptr && finished->kind == JsonKind::kBool && finished->boolean;
  return true;
}

// Loads the run's checkpoint into `t` (initialised with the spec's config).
bool load_checkpoint(const std::string& path, nasdqn::Trainer& t, std::string* error) {
  std::string bytes;
  if (nasdqn_host::read_file(path, &bytes, error) != nasdqn_host::ReadResult::kRead) return false;
  const nasdqn::Status s =
      nasdqn::checkpoint_load(t, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  if (!s.ok()) {
    *error = "checkpoint " + path + " refused: " + s.message;
    return false;
  }
  return true;
}

// Into `buffer`, sized once per run to the configuration's largest
// checkpoint (checkpoint_capacity): a checkpoint grows with the replay
// ring's fill, and a fresh allocation per save would leave the heap holding
// the largest one from whenever the ring first filled (measured: +1.4 MiB
// resident between episodes 200 and 300 of the default protocol).
bool save_checkpoint(const std::string& path, const nasdqn::Trainer& t, std::vector<std::uint8_t>* buffer,
                     std::string* error) {
  std::size_t written = 0;
  const nasdqn::Status s = nasdqn::checkpoint_save(t, buffer->data(), buffer->size(), &written);
  if (!s.ok()) {
    *error = s.message;
    return false;
  }
  return nasdqn_host::write_file_atomic(path, buffer->data(), written, error);
}

// Keeps the header and the first `rows` data rows of a CSV, rewritten
// atomically: rows written after the checkpoint, and a torn last line, are
// dropped and recomputed. A checkpoint is written only after the rows it
// covers were synced, so fewer rows than it covers means the file was
// damaged afterwards; that is refused. With rows = 0 a missing or torn
// header (a run killed while creating its files) is simply written anew.
bool truncate_csv(const std::string& path, const char* header, std::uint32_t rows, std::string* error) {
  std::string text;
  const nasdqn_host::ReadResult read = nasdqn_host::read_file(path, &text, error);
  if (read == nasdqn_host::ReadResult::kFailed || (read == nasdqn_host::ReadResult::kMissing && rows > 0)) {
    *error += "; cannot resume";
    return false;
  }
  const std::string head = std::string(header) + "\n";
  if (text.compare(0, head.size(), head) != 0) {
    const bool torn_header = text.size() < head.size() && head.compare(0, text.size(), text) == 0;
    if (rows > 0 || !torn_header) {
      *error = path + ": line 1 is not the header this version writes; cannot resume";
      return false;
    }
    return nasdqn_host::write_file_atomic(path, head, error);
  }
  std::size_t pos = head.size();
  for (std::uint32_t line = 0; line < rows; ++line) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      *error = path + " has " + std::to_string(line) + " complete rows, its checkpoint covers " +
               std::to_string(rows) + "; cannot resume";
      return false;
    }
    pos = nl + 1;
  }
  if (pos == text.size()) return true;  // nothing to drop
  return nasdqn_host::write_file_atomic(path, text.substr(0, pos), error);
}

// Before a checkpoint: the rows it covers reach the disk first, so that
// after a power cut a checkpoint never covers rows the CSVs lost.
bool sync_rows(nasdqn_host::OutputFile* episodes, nasdqn_host::OutputFile* decisions, std::string* error) {
  return episodes->sync(error) && decisions->sync(error);
}

// Test hook: NASDQN_TEST_SIGINT_AT_EPISODE=N makes the process send itself
// SIGINT when a run completes its N-th episode, so the interrupt-and-resume
// test can stop a run at a known point however fast the machine is. The
// signal takes the same path as one from a terminal or `kill -INT`.
std::uint32_t sigint_test_episode() {
  static const std::uint32_t episode = [] {
    std::string text;
    std::uint32_t v = 0;
    return nasdqn_host::get_env("NASDQN_TEST_SIGINT_AT_EPISODE", &text) && parse_u32(text, &v) ? v : 0u;
  }();
  return episode;
}

}  // namespace

bool check_resumable(const RunSpec& spec, ResumeKind* kind, std::string* error) {
  const std::string stem = run_stem(spec.agent, static_cast<unsigned>(spec.seed));
  RunJsonState state;
  if (!read_run_json_state(run_json_path(spec.out_dir, stem), &state, error)) return false;
  if (state.finished) {
    *kind = ResumeKind::kFinished;
    return true;
  }
  const std::string ckpt = checkpoint_path(spec.out_dir, spec.agent, spec.seed);
  if (!nasdqn_host::path_exists(ckpt)) {
    *kind = ResumeKind::kFromStart;
    return true;
  }
  OwnedTrainer probe;
  if (!make_trainer(spec.config, &probe, error)) return false;
  if (!load_checkpoint(ckpt, *probe.trainer, error)) return false;
  *kind = ResumeKind::kFromCheckpoint;
  return true;
}

namespace {

// The one line a diverged run ends with.
std::string divergence_line(const RunSpec& spec, const nasdqn::Trainer& t) {
  const nasdqn::Divergence& d = t.divergence;
  const std::string where = d.episode_step == 0u ? "at the end of episode " + std::to_string(d.episode)
                                                : "in episode " + std::to_string(d.episode) + ", step " +
                                                      std::to_string(d.episode_step);
  return run_stem(spec.agent, static_cast<unsigned>(spec.seed)) + " diverged " + where + ": " +
         nasdqn::divergence_kind_text(d.kind) +
         " went non-finite (usually dqn.learning_rate too large, or dqn.grad_clip or dqn.huber_delta too loose); " +
         (nasdqn_host::path_exists(checkpoint_path(spec.out_dir, spec.agent, spec.seed))
              ? "its last checkpoint holds finite weights, but --resume would repeat the same run"
              : "no checkpoint was saved before it") +
         ": start a new run with a changed parameter";
}

// Divergence: the rows so far are kept and synced, run.json says where it
// happened, and the checkpoint is left as it was (the last one saved, with
// finite weights; checkpoint_save refuses a diverged trainer anyway).
RunResult stop_diverged(const RunSpec& spec, const std::string& stem, const nasdqn::Trainer& t,
                        nasdqn_host::OutputFile* episodes, nasdqn_host::OutputFile* decisions, RunResult result) {
  std::string error;
  const std::string json = run_json(spec, t, result, nullptr);
  if (!sync_rows(episodes, decisions, &error) || !episodes->close(&error) || !decisions->close(&error) ||
      !nasdqn_host::write_file_atomic(run_json_path(spec.out_dir, stem), json, &error)) {
    result.error = error;
    return result;
  }
  result.ok = true;
  result.diverged = true;
  result.divergence_line = divergence_line(spec, t);
  return result;
}

}  // namespace

RunResult execute_run(const RunSpec& spec, RunProgress* progress) {
  RunResult result;
  std::string error;
  const std::string stem = run_stem(spec.agent, static_cast<unsigned>(spec.seed));
  const std::string ckpt = checkpoint_path(spec.out_dir, spec.agent, spec.seed);
  double previous_seconds = 0, previous_switch_seconds = 0;
  ResumeKind kind = ResumeKind::kFromStart;
  if (spec.resume) {
    if (!check_resumable(spec, &kind, &result.error)) return result;
    if (kind == ResumeKind::kFinished) {
      result.ok = true;
      result.skipped = true;
      if (progress != nullptr) progress->finished.store(true);
      return result;
    }
    if (kind == ResumeKind::kFromCheckpoint) {
      RunJsonState state;
      if (!read_run_json_state(run_json_path(spec.out_dir, stem), &state, &result.error)) return result;
      previous_seconds = state.train_seconds;
      previous_switch_seconds = state.switch_seconds;
    }
  }

  OwnedTrainer owned;
  if (!make_trainer(spec.config, &owned, &result.error)) return result;
  nasdqn::Trainer& trainer = *owned.trainer;
  std::size_t checkpoint_bytes = 0;
  const nasdqn::Status capacity = nasdqn::checkpoint_capacity(spec.config, &checkpoint_bytes);
  if (!capacity.ok()) {
    result.error = capacity.message;
    return result;
  }
  std::vector<std::uint8_t> checkpoint_buffer(checkpoint_bytes);
  if (!nasdqn_host::make_dirs(spec.out_dir + "/runs", &error) ||
      !nasdqn_host::make_dirs(spec.out_dir + "/checkpoints", &error)) {
    result.error = error;
    return result;
  }

  nasdqn_host::OutputFile episodes, decisions;
  if (kind == ResumeKind::kFromCheckpoint) {
    if (!load_checkpoint(ckpt, trainer, &result.error)) return result;
    constexpr auto kAppend = nasdqn_host::OutputFile::Mode::kAppend;
    if (!truncate_csv(episodes_csv_path(spec.out_dir, stem), kEpisodeCsvHeader, trainer.episodes_done,
                      &result.error) ||
        !truncate_csv(decisions_csv_path(spec.out_dir, stem), kDecisionCsvHeader, trainer.arch_updates,
                      &result.error) ||
        !episodes.open(episodes_csv_path(spec.out_dir, stem), kAppend, &result.error) ||
        !decisions.open(decisions_csv_path(spec.out_dir, stem), kAppend, &result.error)) {
      return result;
    }
  } else if (!open_for_write(&episodes, episodes_csv_path(spec.out_dir, stem), kEpisodeCsvHeader, &result.error) ||
             !open_for_write(&decisions, decisions_csv_path(spec.out_dir, stem), kDecisionCsvHeader,
                             &result.error) ||
             !nasdqn_host::sync_dir(spec.out_dir + "/runs", &result.error)) {
    return result;
  }

  RunSink rs;
  rs.trainer = &trainer;
  rs.episodes = &episodes;
  rs.decisions = &decisions;
  rs.progress = progress;
  nasdqn::TrainerSink sink;
  sink.context = &rs;
  sink.on_episode = on_episode;
  sink.on_decision = on_decision;
  sink.on_switch_begin = on_switch_begin;
  sink.on_switch_end = on_switch_end;

  if (progress != nullptr) {
    progress->episodes_total.store(spec.config.total_episodes);
    progress->episodes_done.store(trainer.episodes_done);
    progress->arch_index.store(trainer.current);
    progress->space = trainer.space;
    progress->started_at.store(nasdqn_host::monotonic_seconds());
  }
  const double started = nasdqn_host::monotonic_seconds();
  rs.episode_started = started;
  // Step by step so that a stop request is honoured within one step.
  while (!nasdqn::trainer_finished(trainer)) {
    if (nasdqn_host::stop_requested()) {
      result.interrupted = true;
      break;
    }
    const nasdqn::StepEvents events = nasdqn::trainer_step(trainer, &sink);
    if (events.diverged) break;
    if (!events.episode_ended) continue;
    // A row that did not reach its file ends the run here: the last good
    // checkpoint and the rows before it stay as they are.
    if (!rs.error.empty()) {
      result.error = rs.error;
      return result;
    }
    // An episode ended: the test hook, the periodic checkpoint, the early
    // memory sample.
    const std::uint32_t episode = trainer.episodes_done;
    if (episode == sigint_test_episode()) nasdqn_host::raise_interrupt();
    if (spec.checkpoint_every > 0 && episode % spec.checkpoint_every == 0 && !nasdqn::trainer_finished(trainer)) {
      if (!sync_rows(&episodes, &decisions, &error) || !save_checkpoint(ckpt, trainer, &checkpoint_buffer, &error)) {
        result.error = error;
        return result;
      }
    }
    if (episode == kRssEarlyEpisode) result.rss_mib_early = nasdqn_host::current_private_rss_mib();
  }
  result.train_seconds = previous_seconds + (nasdqn_host::monotonic_seconds() - started);
  result.rss_mib_end = nasdqn_host::current_private_rss_mib();
  result.switch_seconds = previous_switch_seconds + rs.switch_seconds;
  result.switches = trainer.switches;
  result.episodes_done = trainer.episodes_done;
  // The final state is checkpointed too: an interrupted run resumes from
  // here, a finished one keeps its final networks on disk.
  FinalPolicies policies;
  const bool finished = nasdqn::trainer_finished(trainer);
  if (!rs.error.empty()) {
    result.error = rs.error;
    return result;
  }
  if (nasdqn::trainer_diverged(trainer)) return stop_diverged(spec, stem, trainer, &episodes, &decisions, result);
  if (!sync_rows(&episodes, &decisions, &error) || !episodes.close(&error) || !decisions.close(&error) ||
      !save_checkpoint(ckpt, trainer, &checkpoint_buffer, &error) ||
      (finished && !save_final_policy(spec, stem, trainer, &policies, &error)) ||
      !nasdqn_host::write_file_atomic(run_json_path(spec.out_dir, stem),
                                      run_json(spec, trainer, result, finished ? &policies : nullptr), &error)) {
    result.error = error;
    return result;
  }
  if (progress != nullptr) progress->finished.store(true);
  result.ok = true;
  return result;
}

}  // namespace nasdqn_app
