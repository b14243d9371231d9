// ToolPose: where the cutter is. The tool frame T has its origin at the tool tip (the lowest point
// of the cutter on its axis) and its z axis along the tool axis, pointing from the tip to the shank.
#pragma once

#include <Eigen/Core>

namespace vmt::machining {

struct ToolPose {
  Eigen::Vector3d p_WTip = Eigen::Vector3d::Zero();   ///< tip position in the world frame W, mm
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  ///< unit tool axis (tip -> shank) in W
};

/// A circular tool path in the plane perpendicular to world axis `planeAxis`, optionally helical.
/// The sweep is signed: positive is counter-clockwise seen from the positive end of planeAxis
/// (G3 in the RS-274 convention), negative clockwise (G2).
struct ArcMove {
  Eigen::Vector3d startTip_W = Eigen::Vector3d::Zero();  ///< mm
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();    ///< mm; its planeAxis coordinate is ignored
  double sweep_rad = 0.0;                                ///< signed sweep angle, |sweep| <= 2 pi
  int planeAxis = 2;                                     ///< 0: G19 (YZ), 1: G18 (ZX), 2: G17 (XY)
  double axialTravel_mm = 0.0;                           ///< helical rise along +planeAxis

  /// Tip position after the fraction `u` in [0, 1] of the arc.
  Eigen::Vector3d pointAt(double u) const;
  /// Derivative of pointAt with respect to u (mm): the direction of motion at u.
  Eigen::Vector3d tangentAt(double u) const;
  /// Radius of the arc (mm).
  double radius() const;
};

}  // namespace vmt::machining
