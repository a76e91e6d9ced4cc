#include "cli/progress.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "run/agents.h"
#include "host/host.h"

namespace nasdqn_app {

std::string format_duration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

ProgressBoard::~ProgressBoard() { stop(); }

void ProgressBoard::start(const std::vector<RunProgress*>& runs, const std::vector<double>& costs) {
  runs_ = runs;
  costs_ = costs;
  terminal_ = nasdqn_host::stderr_is_terminal();
  if (!terminal_) {
    std::string text;
    unsigned seconds = 30;
    if (nasdqn_host::get_env("NASDQN_PROGRESS_SECONDS", &text)) seconds = static_cast<unsigned>(std::atoi(text.c_str()));
    if (seconds == 0) return;
    line_every_ms_ = seconds * 1000u;
  }
  started_ = nasdqn_host::monotonic_seconds();
  thread_ = std::thread([this] { loop(); });
}

void ProgressBoard::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  thread_.join();
  if (terminal_) draw(true);
}

void ProgressBoard::loop() {
  // Format one line at once, unprinted: the thread's first allocation
  // creates its malloc arena and its first formatting touches its stack, and
  // both should happen before a run's early memory sample (episode 200),
  // not at the first line 30 s in, where they would read as growth.
  (void)overall(nasdqn_host::monotonic_seconds());
  unsigned slept_ms = 0;
  while (!stop_.load()) {
    if (terminal_) {
      draw(false);
      for (int k = 0; k < 5 && !stop_.load(); ++k) nasdqn_host::sleep_milliseconds(100);
      continue;
    }
    // Counted in sleeps, not read off the clock, so that a frozen test
    // clock still gets its lines.
    nasdqn_host::sleep_milliseconds(100);
    slept_ms += 100;
    if (slept_ms < line_every_ms_ || stop_.load()) continue;
    slept_ms = 0;
    const std::string line = "progress: " + overall(nasdqn_host::monotonic_seconds()) + "\n";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
  }
}

std::string ProgressBoard::overall(double now) const {
  double cost_total = 0, cost_done = 0;
  std::size_t finished = 0;
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const RunProgress& p = *runs_[k];
    const double total = p.episodes_total.load();
    cost_total += costs_[k];
    if (p.finished.load()) {
      cost_done += costs_[k];
      ++finished;
    } else if (total > 0) {
      cost_done += costs_[k] * p.episodes_done.load() / total;
    }
  }
  const double elapsed = now - started_;
  const double eta = cost_done > 0 ? elapsed * (cost_total - cost_done) / cost_done : -1;
  char line[256];
  std::snprintf(line, sizeof line, "%zu/%zu runs finished, %5.1f%% of the work, elapsed %s, ETA %s", finished,
                runs_.size(), cost_total > 0 ? 100.0 * cost_done / cost_total : 0.0, format_duration(elapsed).c_str(),
                format_duration(eta).c_str());
  return line;
}

void ProgressBoard::draw(bool final_frame) {
  const double now = nasdqn_host::monotonic_seconds();
  std::string frame;
  if (lines_drawn_ > 0) frame += "\x1b[" + std::to_string(lines_drawn_) + "A";
  int lines = 0;
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    RunProgress& p = *runs_[k];
    const double total = p.episodes_total.load();
    const double done = p.episodes_done.load();
    if (p.finished.load()) continue;
    const double t0 = p.started_at.load();
    if (t0 <= 0 || final_frame) continue;
    const double elapsed = now - t0;
    const double steps_per_s = elapsed > 0 ? static_cast<double>(p.steps_done.load()) / elapsed : 0;
    const double eta = done > 0 ? elapsed * (total - done) / done : -1;
    const std::uint32_t arch = p.arch_index.load();
    const std::string arch_text = arch < p.space.size ? arch_label(p.space.configs[arch]) : "?";
    char line[256];
    std::snprintf(line, sizeof line, "  %-16s ep %5.0f/%-5.0f %5.1f%%  %7.0f steps/s  %-12s ETA %s",
                  p.label.c_str(), done, total, total > 0 ? 100.0 * done / total : 0.0, steps_per_s,
                  arch_text.c_str(), format_duration(eta).c_str());
    frame += "\x1b[2K" + std::string(line) + "\n";
    ++lines;
  }
  frame += "\x1b[2K  overall: " + overall(now) + "\n";
  ++lines;
  // Clear lines left over from a taller previous frame.
  for (int k = lines; k < lines_drawn_; ++k) frame += "\x1b[2K\n";
  if (lines_drawn_ > lines) frame += "\x1b[" + std::to_string(lines_drawn_ - lines) + "A";
  std::fputs(frame.c_str(), stderr);
  std::fflush(stderr);
  lines_drawn_ = lines;
}

}  // namespace nasdqn_app
