// The sink callbacks and the CSV file steps of run_csv.h; the row
// formats are those of common/run_files.h.
#include "run/run_csv.h"

#include <cstdint>
#include <string>

#include "common/text_parse.h"
#include "run/agents.h"

namespace nasdqn_app {
namespace {

std::string list_join(const float* v, std::uint32_t n) {
  std::string s;
  for (std::uint32_t k = 0; k < n; ++k) s += (k ? ";" : "") + format_float(v[k]);
  return s;
}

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

}  // namespace

nasdqn::TrainerSink csv_sink(RunSink* rows) {
  return nasdqn::TrainerSink{rows, on_episode, on_decision, on_switch_begin, on_switch_end};
}

bool open_for_write(nasdqn_host::OutputFile* f, const std::string& path, const char* header, std::string* error) {
  return f->open(path, nasdqn_host::OutputFile::Mode::kTruncate, error) && f->print(error, "%s\n", header) &&
         f->flush(error);
}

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

bool sync_rows(nasdqn_host::OutputFile* episodes, nasdqn_host::OutputFile* decisions, std::string* error) {
  return episodes->sync(error) && decisions->sync(error);
}

}  // namespace nasdqn_app
