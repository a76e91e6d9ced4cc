#include "run/scheduler.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

#include "run/agents.h"
#include "host/host.h"

namespace nasdqn_app {

ScheduleResult run_all(const std::vector<RunSpec>& specs, unsigned jobs, ProgressDisplay* display) {
  std::vector<double> costs(specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) costs[k] = agent_cost(specs[k].config);
  std::vector<std::size_t> order(specs.size());
  std::iota(order.begin(), order.end(), 0u);
  // Longest first; ties keep the listed order (stable).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });

  std::vector<std::unique_ptr<RunProgress>> progress;
  std::vector<RunProgress*> views;
  for (const RunSpec& s : specs) {
    progress.push_back(std::make_unique<RunProgress>());
    progress.back()->label = s.agent + " seed " + std::to_string(s.seed);
    progress.back()->episodes_total.store(s.config.total_episodes);
    views.push_back(progress.back().get());
  }
  const bool terminal = nasdqn_host::stderr_is_terminal();
  display->start(views, costs);

  ScheduleResult result;
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (;;) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= order.size() || nasdqn_host::stop_requested()) return;
      const std::size_t k = order[slot];
      const RunResult r = execute_run(specs[k], progress[k].get());
      progress[k]->finished.store(true);
      std::lock_guard<std::mutex> lock(mu);
      if (!r.ok) {
        // The other runs stop at their next step and checkpoint: a full or
        // failing disk would fail them too, and the error should be the
        // one line the user sees, not one of many.
        nasdqn_host::request_stop();
        result.all_ok = false;
        result.errors.push_back(specs[k].agent + " seed " + std::to_string(specs[k].seed) + ": " + r.error);
      }
      if (r.diverged) result.diverged.push_back(r.divergence_line);
      if (r.interrupted) result.interrupted = true;
      // A failed run's line is its error, printed once the runs stop.
      if (!terminal && r.ok && !r.skipped && !r.diverged) {
        std::fprintf(stderr, "finished %s seed %llu: %u episodes in %.1f s%s\n", specs[k].agent.c_str(),
                     static_cast<unsigned long long>(specs[k].seed), r.episodes_done, r.train_seconds,
                     r.interrupted ? " (interrupted)" : "");
      }
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(specs.size())));
  std::vector<std::thread> threads;
  for (unsigned k = 0; k < n; ++k) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  display->stop();
  if (nasdqn_host::stop_requested()) result.interrupted = true;
  return result;
}

}  // namespace nasdqn_app
