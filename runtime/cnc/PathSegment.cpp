// PathSegment: geometry of lines and (helical) arcs in m.
#include "cnc/PathSegment.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

namespace vmt::cnc {

namespace {
constexpr double kMetresPerMillimetre = 1e-3;
constexpr double kRadiansPerDegree = M_PI / 180;

double spindleSpeedOf(const machining::ToolpathMove& move) {
  switch (move.spindle) {
    case machining::SpindleState::Clockwise: return move.spindleSpeed_rpm;
    case machining::SpindleState::CounterClockwise: return -move.spindleSpeed_rpm;
    case machining::SpindleState::Off: return 0.0;
  }
  return 0.0;
}
}  // namespace

bool PathSegment::rotaryOnly() const { return start_m == end_m && kind == SegmentKind::Line; }

Eigen::Vector3d PathSegment::pointAt(double s) const {
  if (kind == SegmentKind::Line) return rotaryOnly() ? start_m : Eigen::Vector3d(start_m + direction * s);
  const double fraction = s / length;
  const double phi = fraction * sweep_rad;
  return centre_m + radius_m * (std::cos(phi) * radial1 + std::sin(phi) * radial2) + planeNormal * (rise_m * fraction);
}

AxisVector PathSegment::axesAt(double s) const {
  AxisVector axes;
  axes << pointAt(s), rotaryStart_rad + (rotaryEnd_rad - rotaryStart_rad) * (s / length);
  return axes;
}

AxisVector PathSegment::axesTangentAt(double s) const {
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();
  if (kind == SegmentKind::Line) {
    if (!rotaryOnly()) tool = direction;
  } else {
    const double phi = s / length * sweep_rad;
    tool = (radius_m * sweep_rad * (-std::sin(phi) * radial1 + std::cos(phi) * radial2) + planeNormal * rise_m) / length;
  }
  AxisVector tangent;
  tangent << tool, (rotaryEnd_rad - rotaryStart_rad) / length;
  return tangent;
}

double PathSegment::maxTangentComponent(int axis) const {
  if (axis >= 3) return std::abs(rotaryEnd_rad[axis - 3] - rotaryStart_rad[axis - 3]) / length;
  if (kind == SegmentKind::Line) return rotaryOnly() ? 0.0 : std::abs(direction[axis]);
  const double inPlane = radius_m * sweep_rad / length;
  const double axial = std::abs(rise_m) / length;
  // An in-plane axis sees the whole turning in-plane speed; the normal axis only the rise.
  return std::abs(planeNormal[axis]) > 0.5 ? axial : inPlane;
}

std::vector<PathSegment> pathOf(const machining::Toolpath& toolpath) {
  std::vector<PathSegment> path;
  double dwell = 0;
  for (const machining::ToolpathMove& move : toolpath.moves) {
    if (move.kind == machining::MoveKind::Dwell) {
      dwell += move.dwell_s;
      continue;
    }
    PathSegment segment;
    segment.rapid = move.kind == machining::MoveKind::Rapid;
    segment.start_m = move.start_mm * kMetresPerMillimetre;
    segment.end_m = move.end_mm * kMetresPerMillimetre;
    segment.rotaryStart_rad = move.startRotary_deg * kRadiansPerDegree;
    segment.rotaryEnd_rad = move.endRotary_deg * kRadiansPerDegree;
    segment.spindleSpeed_rpm = spindleSpeedOf(move);
    segment.tool = move.tool;
    segment.line = move.line;
    if (move.kind == machining::MoveKind::Arc) {
      const machining::ArcMove& arc = move.arc;
      segment.kind = SegmentKind::Arc;
      segment.planeNormal = Eigen::Vector3d::Unit(arc.planeAxis);
      segment.centre_m = arc.centre_W * kMetresPerMillimetre;
      segment.centre_m[arc.planeAxis] = segment.start_m[arc.planeAxis];
      const Eigen::Vector3d radial = segment.start_m - segment.centre_m;
      segment.radius_m = radial.norm();
      segment.radial1 = radial / segment.radius_m;
      // Positive sweep is counter-clockwise seen from +normal (G3): e2 = n x e1.
      const Eigen::Vector3d turned = segment.planeNormal.cross(segment.radial1);
      segment.radial2 = arc.sweep_rad >= 0 ? turned : Eigen::Vector3d(-turned);
      segment.sweep_rad = std::abs(arc.sweep_rad);
      segment.rise_m = arc.axialTravel_mm * kMetresPerMillimetre;
      segment.length = std::hypot(segment.radius_m * segment.sweep_rad, segment.rise_m);
      segment.feed = move.feed_mmps * kMetresPerMillimetre;
    } else {
      const Eigen::Vector3d chord = segment.end_m - segment.start_m;
      segment.length = chord.norm();
      segment.feed = move.feed_mmps * kMetresPerMillimetre;
      if (segment.length > 0) {
        segment.direction = chord / segment.length;
      } else {
        // Rotary axes only: the parameter is their angle, the feed in degrees per second.
        segment.length = (segment.rotaryEnd_rad - segment.rotaryStart_rad).norm();
        segment.feed = move.feed_mmps * kRadiansPerDegree;
      }
    }
    if (segment.length > 1e-12) {
      segment.dwellBefore_s = dwell;
      dwell = 0;
      path.push_back(segment);
    }
  }
  if (!path.empty()) path.back().dwellAfter_s = dwell;
  return path;
}

double distanceToSegment(const PathSegment& segment, const Eigen::Vector3d& point) {
  if (segment.kind == SegmentKind::Line) {
    if (segment.rotaryOnly()) return (point - segment.start_m).norm();
    const double s = std::clamp((point - segment.start_m).dot(segment.direction), 0.0, segment.length);
    return (point - segment.pointAt(s)).norm();
  }
  // A plane arc: the nearest point is at the polar angle of the point, clamped to the sweep; a
  // helix has no closed form, so the angle is refined by Newton steps on the squared distance.
  const Eigen::Vector3d relative = point - segment.centre_m;
  double phi = std::atan2(relative.dot(segment.radial2), relative.dot(segment.radial1));
  if (phi < 0) phi += 2 * M_PI;
  if (phi > segment.sweep_rad) phi = (phi - segment.sweep_rad < 2 * M_PI - phi) ? segment.sweep_rad : 0.0;
  double s = phi / segment.sweep_rad * segment.length;
  for (int iteration = 0; iteration < 20 && segment.rise_m != 0; ++iteration) {
    const double h = 1e-7 * segment.length;
    auto squared = [&](double at) { return (point - segment.pointAt(std::clamp(at, 0.0, segment.length))).squaredNorm(); };
    const double slope = (squared(s + h) - squared(s - h)) / (2 * h);
    const double curvature = (squared(s + h) - 2 * squared(s) + squared(s - h)) / (h * h);
    if (curvature <= 0) break;
    s = std::clamp(s - slope / curvature, 0.0, segment.length);
  }
  return std::min({(point - segment.pointAt(s)).norm(), (point - segment.start_m).norm(), (point - segment.end_m).norm()});
}

}  // namespace vmt::cnc
