// PathSegment: one block of an NC program as a curve of the machine's six axes X, Y, Z (m) and
// A, B, C (rad), with what the block commands besides the motion (feed, spindle, tool, source
// line). The tool point moves on a line or a (helical) arc; rotary axes move linearly along the
// block (axis interpolation, no tool-centre-point transformation). The CNC plans feed along these
// curves; the G-code reader's Toolpath (mm, degrees) is converted once.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "machining/Toolpath.h"

namespace vmt::cnc {

/// The machine axes in order: X, Y, Z (m), A, B, C (rad).
inline constexpr int kAxisCount = 6;
inline constexpr char kAxisNames[] = "XYZABC";
using AxisVector = Eigen::Matrix<double, kAxisCount, 1>;

enum class SegmentKind { Line, Arc };

struct PathSegment {
  SegmentKind kind = SegmentKind::Line;
  bool rapid = false;                        ///< G0: the machine's rapid speed applies
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();  ///< tool point
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotaryStart_rad = Eigen::Vector3d::Zero();  ///< A, B, C
  Eigen::Vector3d rotaryEnd_rad = Eigen::Vector3d::Zero();
  /// Path parameter: the tool point's path length (m), or, for a block that moves rotary axes
  /// only, their angle sqrt(dA^2 + dB^2 + dC^2) (rad). Feeds and speeds are per this parameter.
  double length = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< lines: unit direction of the tool point
  // Arcs: point(s) = centre + R (cos phi e1 + sin phi e2) + axis h s / L, phi = s sweep / L.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< in the plane of the start point
  Eigen::Vector3d radial1 = Eigen::Vector3d::UnitX();  ///< e1: unit centre -> start
  Eigen::Vector3d radial2 = Eigen::Vector3d::UnitY();  ///< e2: unit, direction of motion at the start
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitZ();  ///< unit axis of the arc plane
  double radius_m = 0;
  double sweep_rad = 0;                      ///< unsigned swept angle
  double rise_m = 0;                         ///< helical travel along planeNormal
  double feed = 0;                           ///< programmed feed per path parameter (m/s, or rad/s); 0 for rapids
  double spindleSpeed_rpm = 0;               ///< signed: positive M3, negative M4, 0 M5
  int tool = 0;
  int line = 0;                              ///< 1-based line of the program
  double dwellBefore_s = 0;                  ///< G4 dwells between the previous segment and this one
  double dwellAfter_s = 0;                   ///< last segment only: G4 dwells after the motion

  /// Whether only rotary axes move (the path parameter is an angle).
  bool rotaryOnly() const;
  /// Tool point at path parameter s.
  Eigen::Vector3d pointAt(double s) const;
  /// All six axes at path parameter s.
  AxisVector axesAt(double s) const;
  /// Derivative of the six axes with respect to the path parameter (its tool point part is the
  /// unit tangent, or zero for a rotary-only block).
  AxisVector axesTangentAt(double s) const;
  /// Largest |component| of axesTangentAt on `axis` over the segment (an arc's in-plane axes see
  /// the whole turning speed).
  double maxTangentComponent(int axis) const;
};

/// The segments of a toolpath, converted to m and rad; moves of zero length are dropped, dwells
/// become the rest before the next segment (or after the last).
std::vector<PathSegment> pathOf(const machining::Toolpath& toolpath);

/// Distance (m) from `point` to the nearest tool point of the segment.
double distanceToSegment(const PathSegment& segment, const Eigen::Vector3d& point);

}  // namespace vmt::cnc
