// run.json written (run_json) and read back for resume (run_json.h).
#include "run/run_json.h"

#include <cstdio>
#include <string>
#include <vector>

#include "common/text_parse.h"
#include "host/host.h"
#include "report/json_mini.h"
#include "run/agents.h"

namespace nasdqn_app {
namespace {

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

}  // namespace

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

}  // namespace nasdqn_app
