// FeedPlanner: the CNC's look-ahead over a whole program. It turns the path into a raw motion of
// constant-speed phases (speed jumps allowed) that two moving-average (FIR) filters in series then
// make acceleration- and jerk-limited on every axis (FirTrajectory). The planner picks each
// phase's speed so that, after filtering:
//   - no axis exceeds its velocity, acceleration or jerk limit,
//   - a corner between blocks is rounded by at most the contour tolerance (no stop unless needed),
//   - an arc's radius shrinks by at most the contour tolerance.
// The rules and their derivation are in docs/cnc.md; in short, with T1 the acceleration filter,
// T2 the jerk filter and tau = T1 + T2:
//   T1 = max over blocks and axes F |t_i| / A_i, T2 = max F |t_i| / J_i / T1 (both
//   sqrt(max F |t_i| / J_i) when that exceeds T1: the acceleration limit is then not reached),
//   every constant-speed phase lasts at least tau (speed jumps are isolated, so each is filtered
//   alone: acceleration <= jump / T1, jerk <= jump / (T1 T2)),
//   a corner of direction change d = u2 - u1 is taken at F_c <= tol / (m |d|) with
//   m = T1 / 8 + T2^2 / (24 T1) (the half first moment of the filters' trapezoidal kernel) and
//   F_c |d_i| <= min(A_i T1, J_i T1 T2) (a third of it next to an arc, whose centripetal
//   acceleration and jerk take the other thirds),
//   an arc of radius R runs at one speed w with w^2 / R <= min(A, J T1) / 3, w^3 / R^2 <= J / 3 and
//   R (1 - sinc(w T1 / 2R) sinc(w T2 / 2R)) <= tol.
// A rest-to-rest straight move at feed F then follows exactly the 7-segment jerk-limited S-curve
// (T = L/F + F/A + A/J, or L/F + 2 sqrt(F/J) when F J < A^2), and blocks in line run through at feed.
// Rotary axes move with the block's path parameter; blocks that move rotary axes only (their feed
// in angle per time) start and end at rest.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cnc/PathSegment.h"

namespace vmt::cnc {

/// Per axis X, Y, Z in m/s, m/s2, m/s3 and A, B, C in rad/s, rad/s2, rad/s3.
struct AxisLimits {
  AxisVector velocity = (AxisVector() << 1, 1, 1, 10, 10, 10).finished();
  AxisVector acceleration = (AxisVector() << 10, 10, 10, 50, 50, 50).finished();
  AxisVector jerk = (AxisVector() << 100, 100, 100, 1000, 1000, 1000).finished();
};

struct PlannerSettings {
  AxisLimits limits;
  double contourTolerance_m = 1e-5;  ///< largest rounding of corners and arcs
  double feedOverride = 1.0;         ///< factor on programmed feeds (not on rapids)
  double toolChangeTime_s = 0.0;     ///< the machine at rest while a tool is changed
};

/// A stretch of the raw (unfiltered) motion at constant speed along one segment, or at rest.
struct RawPhase {
  double start_s = 0;
  double duration_s = 0;
  int segment = -1;          ///< index into the path; -1: at rest at `restAxes`
  double startParameter = 0; ///< path parameter (PathSegment::length) where the phase starts
  double speed = 0;          ///< of the path parameter: m/s, or rad/s for rotary-only blocks
  AxisVector restAxes = AxisVector::Zero();
};

/// What the program commands besides the motion, from `time_s` on (filtered time).
struct CommandChange {
  double time_s = 0;
  double spindleSpeed_rpm = 0;  ///< signed: M3 positive, M4 negative
  int tool = 0;
};

struct MotionPlan {
  double accelerationFilter_s = 0;  ///< T1
  double jerkFilter_s = 0;          ///< T2
  std::vector<RawPhase> phases;     ///< consecutive, from t = 0
  std::vector<double> cornerSpeeds;   ///< per junction k (before segment k; last: the end); 0 at stops
  std::vector<double> segmentSpeeds;  ///< cruise speed per segment (of its path parameter)
  std::vector<CommandChange> commands;
  double duration_s = 0;            ///< until the filtered motion is at rest at the end (and a final dwell is over)
  AxisVector startAxes = AxisVector::Zero();
};

/// Plans the raw phases of a path. The path must not be empty.
MotionPlan planFeed(const std::vector<PathSegment>& path, const PlannerSettings& settings);

/// m of the corner rule: the largest distance of the filtered corner from the sharp corner per
/// speed and per |u2 - u1| (s).
double cornerRoundingTime(double accelerationFilter_s, double jerkFilter_s);

/// Factor by which the two filters shrink a circle run at angular speed w (rad/s).
double circleShrinkFactor(double angularSpeed_radps, double accelerationFilter_s, double jerkFilter_s);

}  // namespace vmt::cnc
