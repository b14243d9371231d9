// Clock arithmetic of sample(start, interval), shared by generated models.
//
// sample() is true at t = start + i * interval, i = 0, 1, 2, ... (MLS 3.7.5). Event times are
// computed from the integer index, never by adding the interval repeatedly, so the 10^5-th sample
// of a 1 ms position loop is still exactly on its grid; a time within a relative 1e-12 of a grid
// point counts as that point.
#pragma once

#include <cmath>
#include <limits>

namespace vmt::runtime {

inline double sampleTolerance(double t) { return 1e-12 * std::fmax(1.0, std::fabs(t)); }

// The first sample time after t (or at t when `inclusive`).
inline double nextSample(double t, bool inclusive, double start, double interval) {
  if (!(interval > 0)) return std::numeric_limits<double>::infinity();
  if (t < start - sampleTolerance(start)) return start;
  double k = std::floor((t - start) / interval);
  double candidate = start + k * interval;
  if (std::fabs(candidate - t) <= sampleTolerance(t)) return inclusive ? candidate : start + (k + 1) * interval;
  candidate = start + (k + 1) * interval;
  if (std::fabs(candidate - t) <= sampleTolerance(t)) return inclusive ? candidate : start + (k + 2) * interval;
  return candidate;
}

// Whether t is one of the sample times.
inline bool sampleDue(double t, double start, double interval) {
  if (!(interval > 0) || t < start - sampleTolerance(start)) return false;
  double k = std::round((t - start) / interval);
  return std::fabs(start + k * interval - t) <= sampleTolerance(t);
}

}  // namespace vmt::runtime
