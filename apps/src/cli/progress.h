// Live progress on stderr while runs execute: one line per running run
// (agent, seed, episode, %, steps/s, current architecture, ETA) and an
// overall line, redrawn in place on a terminal. Off a terminal the board is
// silent and the scheduler prints one line per finished run instead.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

#include "run/run_one.h"

namespace nasdqn_app {

class ProgressBoard {
 public:
  // `runs` and `costs` (relative cost per run) must outlive the board.
  ProgressBoard(const std::vector<RunProgress*>& runs, const std::vector<double>& costs);
  ~ProgressBoard();
  void start();
  void stop();

 private:
  void loop();
  void draw(bool final_frame);

  std::vector<RunProgress*> runs_;
  std::vector<double> costs_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  int lines_drawn_ = 0;
  double started_ = 0;
};

// "1h02m", "3m05s", "42s"
std::string format_duration(double seconds);

}  // namespace nasdqn_app
