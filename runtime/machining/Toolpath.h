// Toolpath: the kinematic content of an NC program, as the G-code reader produces it and vmt-cut
// follows it. Positions are tool tip positions in mm in the workpiece frame (G54 taken as the
// identity: the stock is given in program coordinates).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "machining/ToolPose.h"

namespace vmt::machining {

enum class MoveKind { Rapid, Linear, Arc, Dwell };
enum class SpindleState { Off, Clockwise, CounterClockwise };

struct ToolpathMove {
  MoveKind kind = MoveKind::Linear;
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d startRotary_deg = Eigen::Vector3d::Zero();  ///< rotary axes A, B, C (degrees)
  Eigen::Vector3d endRotary_deg = Eigen::Vector3d::Zero();
  ArcMove arc;                      ///< only for MoveKind::Arc
  double dwell_s = 0.0;             ///< only for MoveKind::Dwell (G4 P): the axes stand still
  double feed_mmps = 0.0;           ///< programmed feed; 0 for rapids (the machine's rapid speed applies);
                                    ///< degrees per second when only rotary axes move (RS-274/NGC)
  double spindleSpeed_rpm = 0.0;    ///< programmed S
  SpindleState spindle = SpindleState::Off;
  int tool = 0;                     ///< tool in the spindle (last T with M6)
  int line = 0;                     ///< 1-based line of the program
};

struct Toolpath {
  std::vector<ToolpathMove> moves;
};

}  // namespace vmt::machining
