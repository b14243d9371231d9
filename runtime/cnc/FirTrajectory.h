// FirTrajectory: the CNC's setpoints. The raw motion of a MotionPlan (constant-speed phases with
// speed jumps) is filtered by two moving averages in series, of lengths T1 and T2 (causal): the
// interpolator of an FIR-type CNC. The filters act on every axis alike, so the path keeps its
// shape except where the plan allows rounding.
//
// Evaluated exactly at any time, not on a sampling grid: with P1 and P2 the first and second
// time integrals of the raw position q (closed forms per phase, lines and arcs),
//   position     = [P2(t) - P2(t-T1) - P2(t-T2) + P2(t-T1-T2)] / (T1 T2)
//   velocity     = the same with P1, acceleration with q, jerk with dq/dt.
// The integrals are accumulated relative to the program's start point in long double, so the
// differences keep about 1e-12 m over hours of program.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cnc/FeedPlanner.h"
#include "cnc/PathSegment.h"

namespace vmt::cnc {

/// Setpoints of the six axes: X, Y, Z in m, m/s, m/s2, m/s3; A, B, C in rad, rad/s, rad/s2, rad/s3.
struct AxisSetpoint {
  AxisVector position = AxisVector::Zero();
  AxisVector velocity = AxisVector::Zero();
  AxisVector acceleration = AxisVector::Zero();
  AxisVector jerk = AxisVector::Zero();
};

class FirTrajectory {
 public:
  FirTrajectory(std::vector<PathSegment> path, MotionPlan plan);

  /// Setpoints at time t (s); before 0 and after the end the machine rests at the path's ends.
  AxisSetpoint at(double time_s) const;
  /// Raw (unfiltered) axis positions at time t.
  AxisVector rawPosition(double time_s) const;

  /// Distance (m) from `point` to the programmed path, searched among the segments that the raw
  /// motion runs through in [fromTime, toTime] and their neighbours.
  double distanceToPath(const Eigen::Vector3d& point, double fromTime_s, double toTime_s) const;

  const MotionPlan& plan() const { return plan_; }
  const std::vector<PathSegment>& path() const { return path_; }

 private:
  using AxisVectorL = Eigen::Matrix<long double, kAxisCount, 1>;
  /// Raw axes relative to the start as a + b s + R (cos(phi0 + w s) e1 + sin(phi0 + w s) e2).
  struct PhaseMotion {
    AxisVector offset = AxisVector::Zero();
    AxisVector velocity = AxisVector::Zero();
    double radius = 0, phase0 = 0, angularSpeed = 0;
    AxisVector radial1 = AxisVector::Zero(), radial2 = AxisVector::Zero();
  };
  struct Integrals {
    AxisVectorL first, second;  ///< P1, P2 at the phase start
  };
  struct RawState {
    AxisVectorL first, second;
    AxisVector position, velocity;
  };

  struct PhaseValue {
    AxisVector position, velocity, first, second;  ///< q, dq/dt and their integrals over [0, s] of the phase
  };

  PhaseValue phaseValue(size_t phase, double s) const;
  RawState raw(double time_s) const;

  std::vector<PathSegment> path_;
  MotionPlan plan_;
  std::vector<PhaseMotion> motions_;
  std::vector<Integrals> integrals_;
  std::vector<double> phaseStarts_s_;
};

}  // namespace vmt::cnc
