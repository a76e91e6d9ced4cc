// The run loop of execute_run (run/run_one.h): resume or start, step the
// trainer until it finishes, a stop is requested or it diverges,
// checkpoint on the way, and end with the files a finished, interrupted or
// diverged run leaves. The files themselves are the other run/ files':
// the CSVs (run_csv.h), run.json (run_json.h), the policies
// (final_policies.h), the checkpoint and lock (run_resume.h).
#include "run/run_one.h"

#include <cstdint>
#include <string>
#include <vector>

#include "common/run_files.h"
#include "common/text_parse.h"
#include "host/host.h"
#include "nasdqn/checkpoint.h"
#include "run/final_policies.h"
#include "run/owned_trainer.h"
#include "run/plant_pipe.h"
#include "run/run_csv.h"
#include "run/run_json.h"
#include "run/run_resume.h"

namespace nasdqn_app {
namespace {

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
  nasdqn::TrainerSink sink = csv_sink(&rs);

  if (progress != nullptr) {
    progress->episodes_total.store(spec.config.total_episodes);
    progress->episodes_done.store(trainer.episodes_done);
    progress->arch_index.store(trainer.current);
    progress->space = trainer.space;
    progress->started_at.store(nasdqn_host::monotonic_seconds());
  }
  const double started = nasdqn_host::monotonic_seconds();
  rs.episode_started = started;
  // What run.json says of the run so far: its seconds (those of earlier
  // invocations included), its switches and episodes.
  const auto account = [&] {
    result.train_seconds = previous_seconds + (nasdqn_host::monotonic_seconds() - started);
    result.switch_seconds = previous_switch_seconds + rs.switch_seconds;
    result.switches = trainer.switches;
    result.episodes_done = trainer.episodes_done;
  };
  if (spec.pipe != nullptr && !pipe_ready(*spec.pipe, trainer.episodes_done, nasdqn::trainer_finished(trainer))) {
    result.error = spec.pipe->error;
    return result;
  }
  // Step by step so that a stop request is honoured within one step.
  while (!nasdqn::trainer_finished(trainer)) {
    if (nasdqn_host::stop_requested()) {
      result.interrupted = true;
      break;
    }
    nasdqn::StepEvents events;
    if (spec.pipe == nullptr) {
      events = nasdqn::trainer_step(trainer, &sink);
    } else {
      const PipeStep got = pipe_step(*spec.pipe, trainer, &sink, &events);
      if (got == PipeStep::kEndOfInput) {
        // A stop signal interrupts a blocked read as well.
        (nasdqn_host::stop_requested() ? result.interrupted : result.end_of_input) = true;
        break;
      }
      if (got != PipeStep::kStepped) {
        result.error = spec.pipe->error;
        return result;
      }
    }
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
      // run.json follows every checkpoint with the seconds spent up to it,
      // so that a run killed without warning (SIGKILL, power loss) resumes
      // with the time of the work it keeps, not from zero. A kill between
      // the two writes loses at most one checkpoint interval's seconds.
      account();
      if (!sync_rows(&episodes, &decisions, &error) || !save_checkpoint(ckpt, trainer, &checkpoint_buffer, &error) ||
          !nasdqn_host::write_file_atomic(run_json_path(spec.out_dir, stem),
                                          run_json(spec, trainer, result, nullptr), &error)) {
        result.error = error;
        return result;
      }
    }
    if (episode == kRssEarlyEpisode) result.rss_mib_early = nasdqn_host::current_private_rss_mib();
  }
  account();
  result.rss_mib_end = nasdqn_host::current_private_rss_mib();
  if (trainer.awaiting_tell) {
    // A pipe run stopped inside an episode: its rows are kept (a resume
    // cuts them back), its last checkpoint and run.json stay as they are.
    result.mid_episode = true;
    if (!sync_rows(&episodes, &decisions, &error) || !episodes.close(&error) || !decisions.close(&error)) {
      result.error = error;
      return result;
    }
    result.ok = true;
    return result;
  }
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
