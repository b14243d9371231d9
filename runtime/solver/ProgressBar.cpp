// See ProgressBar.h.
#include "solver/ProgressBar.h"

#include <algorithm>
#include <cstdio>

namespace vmt::runtime {

ProgressBar::ProgressBar(double startTime, double stopTime, bool enabled)
    : startTime_(startTime), stopTime_(stopTime), enabled_(enabled), start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fputs("\r\033[K", stderr);
}

void ProgressBar::update(double time, long steps) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  constexpr int width = 30;
  const double fraction = std::clamp((time - startTime_) / (stopTime_ - startTime_), 0.0, 1.0);
  const int filled = static_cast<int>(fraction * width);
  char bar[width + 1];
  std::fill(bar, bar + width, ' ');
  std::fill(bar, bar + filled, '=');
  bar[width] = '\0';
  std::fprintf(stderr, "\r[%s] %3.0f%%  t = %-12.6g wall %.1f s  %ld steps\033[K", bar, 100 * fraction, time,
               std::chrono::duration<double>(now - start_).count(), steps);
  std::fflush(stderr);
}

}  // namespace vmt::runtime
