// PathSegment: one block of an NC program as a curve in machine units (m), parametrised by arc
// length, with what the block commands besides the motion (feed, spindle, tool, source line).
// The CNC plans feed along these curves; the G-code reader's Toolpath (mm) is converted once.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "machining/Toolpath.h"

namespace vmt::cnc {

enum class SegmentKind { Line, Arc };

struct PathSegment {
  SegmentKind kind = SegmentKind::Line;
  bool rapid = false;                        ///< G0: the machine's rapid speed applies
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
  double length_m = 0;                       ///< arc length (helix included)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< lines: unit direction
  // Arcs: point(s) = centre + R (cos phi e1 + sin phi e2) + axis h s / L, phi = s sweep / L.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< in the plane of the start point
  Eigen::Vector3d radial1 = Eigen::Vector3d::UnitX();  ///< e1: unit centre -> start
  Eigen::Vector3d radial2 = Eigen::Vector3d::UnitY();  ///< e2: unit, direction of motion at the start
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitZ();  ///< unit axis of the arc plane
  double radius_m = 0;
  double sweep_rad = 0;                      ///< unsigned swept angle
  double rise_m = 0;                         ///< helical travel along planeNormal
  double feed_mps = 0;                       ///< programmed feed (0 for rapids)
  double spindleSpeed_rpm = 0;               ///< signed: positive M3, negative M4, 0 M5
  int tool = 0;
  int line = 0;                              ///< 1-based line of the program
  double dwellBefore_s = 0;                  ///< G4 dwells between the previous segment and this one
  double dwellAfter_s = 0;                   ///< last segment only: G4 dwells after the motion

  Eigen::Vector3d pointAt(double s_m) const;
  /// Unit tangent at arc length s.
  Eigen::Vector3d tangentAt(double s_m) const;
  /// Largest |component| of the unit tangent on axis `axis` over the segment (1 for an in-plane
  /// axis of an arc, whose tangent turns).
  double maxTangentComponent(int axis) const;
};

/// The segments of a toolpath, converted from mm to m; moves of zero length are dropped, dwells
/// become the rest before the next segment (or after the last).
std::vector<PathSegment> pathOf(const machining::Toolpath& toolpath);

/// Distance (m) from `point` to the nearest point of the segment.
double distanceToSegment(const PathSegment& segment, const Eigen::Vector3d& point);

}  // namespace vmt::cnc
