// Algorithm 1 end to end on short runs: switches only at interval
// boundaries, replay pruned to its newest 25%, target = online after a
// switch, Random-NAS never scored, fixed agents never switch.
#include <doctest/doctest.h>

#include <cstring>
#include <vector>

#include "nasdqn/golden.h"
#include "nasdqn/trainer.h"
#include "support/trainer_fixture.h"

using namespace nasdqn;
using nasdqn_test::TrainerBox;

namespace {
struct Log {
  Trainer* trainer = nullptr;
  std::vector<EpisodeRecord> episodes;
  std::vector<DecisionRecord> decisions;
  std::vector<bool> target_equals_online;  // checked inside on_decision
  int switch_brackets = 0;
};

TrainerSink sink_for(Log& log) {
  TrainerSink s;
  s.context = &log;
  s.on_episode = [](void* c, const EpisodeRecord& r) { static_cast<Log*>(c)->episodes.push_back(r); };
  s.on_decision = [](void* c, const DecisionRecord& r) {
    Log& l = *static_cast<Log*>(c);
    l.decisions.push_back(r);
    const Trainer& t = *l.trainer;
    l.target_equals_online.push_back(
        std::memcmp(t.online.params, t.target.params, param_count(t.online.arch) * sizeof(float)) == 0);
  };
  s.on_switch_begin = [](void* c) { static_cast<Log*>(c)->switch_brackets += 1; };
  s.on_switch_end = [](void* c) { static_cast<Log*>(c)->switch_brackets += 1; };
  return s;
}

TrainerConfig short_run(std::uint32_t agent_index) {
  TrainerConfig c = golden_config(agent_index);
  c.total_episodes = 12;
  c.interval_episodes = 3;
  return c;
}
}  // namespace

TEST_CASE("the configuration changes only at interval boundaries") {
  for (std::uint32_t agent = 0; agent < 2; ++agent) {
    TrainerBox box(short_run(agent));
    Log log;
    log.trainer = &*box;
    const TrainerSink sink = sink_for(log);
    trainer_run(*box, &sink);
    REQUIRE(log.episodes.size() == 12u);
    REQUIRE(log.decisions.size() == 4u);
    int changes = 0;
    for (std::size_t e = 1; e < log.episodes.size(); ++e) {
      if (log.episodes[e].arch_index != log.episodes[e - 1].arch_index) {
        ++changes;
        CHECK(log.episodes[e].episode % 3u == 1u);  // first episode of an interval
      }
    }
    // Random-NAS switches almost surely; the learned controller may re-pick.
    CHECK(changes >= (agent == 1 ? 2 : 1));
    for (std::size_t k = 0; k < log.decisions.size(); ++k) {
      const DecisionRecord& d = log.decisions[k];
      CHECK(d.update == k + 1);
      CHECK(d.episode == 3u * (k + 1));
      CHECK(d.interval_episodes == 3u);
      // The score is the mean return of the interval just finished.
      const float sum = log.episodes[3 * k].episode_return + log.episodes[3 * k + 1].episode_return +
                        log.episodes[3 * k + 2].episode_return;
      CHECK(d.interval_score == sum / 3.0f);
      CHECK(d.switched == (d.sample.chosen != d.previous_index));
    }
  }
}

TEST_CASE("a switch prunes the replay to its newest 25% and leaves target == online") {
  TrainerBox box(short_run(1));
  Log log;
  log.trainer = &*box;
  const TrainerSink sink = sink_for(log);
  int switches = 0;
  while (!trainer_finished(*box)) {
    const std::size_t before = log.decisions.size();
    trainer_step(*box, &sink);
    if (log.decisions.size() > before && log.decisions.back().switched) {
      const DecisionRecord& d = log.decisions.back();
      ++switches;
      CHECK(d.replay_after == replay_kept_count(d.replay_before, 0.25f));
      CHECK(box->replay.size == d.replay_after);
      CHECK(log.target_equals_online.back());
      CHECK(box->online.arch == box->space.configs[d.sample.chosen]);
      CHECK(d.q_drift_max >= d.q_drift_mean);
      CHECK(d.q_drift_mean >= 0.0f);
    }
  }
  CHECK(switches >= 2);
  CHECK(log.switch_brackets == 2 * switches);
}

TEST_CASE("Random-NAS never calls UpdateScore; NAS-DQN does at every update") {
  TrainerBox random(short_run(1));
  trainer_run(*random, nullptr);
  CHECK(random->arch_updates == 4u);
  CHECK(random->controller.score_updates == 0u);
  CHECK(random->controller.best_count == 0u);

  TrainerBox nas(short_run(0));
  Log log;
  log.trainer = &*nas;
  const TrainerSink sink = sink_for(log);
  trainer_run(*nas, &sink);
  CHECK(nas->controller.score_updates == 4u);
  // eps_k in the records: sampled with the decayed value of each update.
  float eps = 1.0f;
  for (const DecisionRecord& d : log.decisions) {
    eps = eps * 0.5f > 0.1f ? eps * 0.5f : 0.1f;
    CHECK(d.score_updated);
    CHECK(d.sample.epsilon == eps);
    CHECK(d.epsilon_after == eps);
  }
}

TEST_CASE("fixed agents never switch and keep their architecture") {
  const ArchConfig expect[] = {fixed_small(), fixed_medium(), fixed_large()};
  for (std::uint32_t agent = 2; agent < 5; ++agent) {
    TrainerBox box(short_run(agent));
    Log log;
    log.trainer = &*box;
    const TrainerSink sink = sink_for(log);
    trainer_run(*box, &sink);
    CHECK(box->switches == 0u);
    CHECK(box->online.arch == expect[agent - 2]);
    for (const DecisionRecord& d : log.decisions) CHECK(!d.switched);
    for (const EpisodeRecord& e : log.episodes) CHECK(e.arch == expect[agent - 2]);
  }
}

TEST_CASE("the target network syncs every target_sync_steps environment steps") {
  TrainerConfig c = short_run(2);
  c.total_episodes = 4;
  TrainerBox box(c);
  const std::size_t n = param_count(box->online.arch);
  for (std::uint64_t step = 1; step <= 160; ++step) {
    trainer_step(*box, nullptr);
    const bool equal = std::memcmp(box->online.params, box->target.params, n * sizeof(float)) == 0;
    if (step % 25 == 0) CHECK(equal);
    // After learning starts (step 50) an update between syncs moves online.
    if (step > 50 && step % 25 != 0) CHECK(!equal);
  }
}

TEST_CASE("final_architecture_update = false skips only the update after the last episode") {
  TrainerConfig c = short_run(1);  // Random-NAS: switches at (almost) every update
  TrainerBox faithful(c);
  trainer_run(*faithful, nullptr);
  c.final_architecture_update = false;
  TrainerBox keep(c);
  Log log;
  log.trainer = &*keep;
  const TrainerSink sink = sink_for(log);
  trainer_run(*keep, &sink);
  CHECK(faithful->arch_updates == 4u);
  CHECK(keep->arch_updates == 3u);
  CHECK(keep->interval_episodes == 0u);
  // The network kept is the one the last episode trained.
  CHECK(keep->online.arch == log.episodes.back().arch);
  CHECK(keep->total_steps == faithful->total_steps);
}
