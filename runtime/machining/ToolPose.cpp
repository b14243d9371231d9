// ToolPose / ArcMove: arc parametrisation shared by the removal code, the G-code reader and vmt-cut.
#include "machining/ToolPose.h"

#include <cmath>

namespace vmt::machining {

namespace {
/// Radius vector (centre to point) of the arc at fraction u, in the plane axes (planeAxis + 1,
/// planeAxis + 2).
Eigen::Vector2d radiusAt(const ArcMove& arc, double u) {
  const int first = (arc.planeAxis + 1) % 3;
  const int second = (arc.planeAxis + 2) % 3;
  const double radial1 = arc.startTip_W[first] - arc.centre_W[first];
  const double radial2 = arc.startTip_W[second] - arc.centre_W[second];
  const double angle = u * arc.sweep_rad;
  return {std::cos(angle) * radial1 - std::sin(angle) * radial2, std::sin(angle) * radial1 + std::cos(angle) * radial2};
}
}  // namespace

double ArcMove::radius() const { return radiusAt(*this, 0.0).norm(); }

Eigen::Vector3d ArcMove::pointAt(double u) const {
  const Eigen::Vector2d radial = radiusAt(*this, u);
  Eigen::Vector3d point = startTip_W;
  point[(planeAxis + 1) % 3] = centre_W[(planeAxis + 1) % 3] + radial.x();
  point[(planeAxis + 2) % 3] = centre_W[(planeAxis + 2) % 3] + radial.y();
  point[planeAxis] += u * axialTravel_mm;
  return point;
}

Eigen::Vector3d ArcMove::tangentAt(double u) const {
  // d/du of the rotated radius is sweep times the radius turned by +90 degrees.
  const Eigen::Vector2d radial = radiusAt(*this, u);
  Eigen::Vector3d tangent;
  tangent[(planeAxis + 1) % 3] = -sweep_rad * radial.y();
  tangent[(planeAxis + 2) % 3] = sweep_rad * radial.x();
  tangent[planeAxis] = axialTravel_mm;
  return tangent;
}

}  // namespace vmt::machining
