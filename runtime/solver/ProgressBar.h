// A one-line progress display on stderr: simulated time against the stop time, wall time, steps.
// It is only meant for a terminal (runModel enables it when stderr is a tty and --quiet is not
// given), redraws at most ten times a second so that it costs nothing per step, and erases itself
// when done so the statistics that follow start on a clean line.
#pragma once

#include <chrono>

namespace vmt::runtime {

class ProgressBar {
 public:
  ProgressBar(double startTime, double stopTime, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(double time, long steps);

 private:
  double startTime_, stopTime_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

}  // namespace vmt::runtime
