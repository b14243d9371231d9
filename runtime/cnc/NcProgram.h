// NcProgram: a G-code program as the CNC runs it on a machine: read (the machining engine's
// RS-274 reader), planned (FeedPlanner) and interpolated (FirTrajectory), in machine coordinates:
// the program's zero sits at `origin` of the machine axes (X, Y, Z in m, A, B, C in rad).
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "cnc/FirTrajectory.h"

namespace vmt::cnc {

/// A program that cannot run: every diagnostic of the reader ("file:line: error: ...") or the
/// planner's reason, one per line.
class ProgramError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class NcProgram {
 public:
  static NcProgram fromFile(const std::string& path, const PlannerSettings& settings, const AxisVector& origin);
  static NcProgram fromText(const std::string& text, const std::string& fileName, const PlannerSettings& settings,
                            const AxisVector& origin);

  /// Axis setpoints (machine coordinates) at time t.
  AxisSetpoint setpoint(double time_s) const;
  /// Spindle command (signed rpm) and tool in the spindle at time t.
  CommandChange commandAt(double time_s) const;
  /// Distance of a tool point (machine coordinates, m) from the programmed path, searched among the blocks run in
  /// [t - lookBack, t].
  double contourError(const Eigen::Vector3d& machinePoint_m, double time_s, double lookBack_s) const;
  /// Until the filtered motion rests at the program's end.
  double duration_s() const { return trajectory_.plan().duration_s; }
  const FirTrajectory& trajectory() const { return trajectory_; }
  const AxisVector& origin() const { return origin_; }

 private:
  NcProgram(FirTrajectory trajectory, const AxisVector& origin) : trajectory_(std::move(trajectory)), origin_(origin) {}

  FirTrajectory trajectory_;
  AxisVector origin_;
};

}  // namespace vmt::cnc
