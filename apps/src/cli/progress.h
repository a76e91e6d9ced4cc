// Live progress on stderr while runs execute: one line per running run
// (agent, seed, episode, %, steps/s, current architecture, ETA) and an
// overall line, redrawn in place on a terminal. Off a terminal (nohup,
// Slurm, a pipe) the overall line is printed as a plain line every 30 s
// (NASDQN_PROGRESS_SECONDS overrides it; 0 turns it off), beside the
// scheduler's line per finished run, so that a log shows a long run is
// alive and when it will end.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

#include "run/run_one.h"
#include "run/scheduler.h"

namespace nasdqn_app {

class ProgressBoard : public ProgressDisplay {
 public:
  ProgressBoard() = default;
  ~ProgressBoard() override;
  void start(const std::vector<RunProgress*>& runs, const std::vector<double>& costs) override;
  void stop() override;

 private:
  void loop();
  void draw(bool final_frame);
  // The overall figures: "3/70 runs finished, 12.3% of the work, elapsed
  // 2m10s, ETA 15m20s".
  std::string overall(double now) const;

  std::vector<RunProgress*> runs_;
  std::vector<double> costs_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  int lines_drawn_ = 0;
  double started_ = 0;
  bool terminal_ = false;
  unsigned line_every_ms_ = 30000;  // off a terminal
};

// "1h02m", "3m05s", "42s"
std::string format_duration(double seconds);

}  // namespace nasdqn_app
