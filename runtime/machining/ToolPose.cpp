// ToolPose / ArcMove: arc parametrisation shared by the removal code, the G-code reader and vmt-cut.
#include "machining/ToolPose.h"

#include <cmath>

namespace vmt::machining {

double ArcMove::radius() const {
  const int first = (planeAxis + 1) % 3;
  const int second = (planeAxis + 2) % 3;
  return std::hypot(startTip_W[first] - centre_W[first], startTip_W[second] - centre_W[second]);
}

Eigen::Vector3d ArcMove::pointAt(double u) const {
  const int first = (planeAxis + 1) % 3;
  const int second = (planeAxis + 2) % 3;
  const double radial1 = startTip_W[first] - centre_W[first];
  const double radial2 = startTip_W[second] - centre_W[second];
  const double angle = u * sweep_rad;
  Eigen::Vector3d point = startTip_W;
  point[first] = centre_W[first] + std::cos(angle) * radial1 - std::sin(angle) * radial2;
  point[second] = centre_W[second] + std::sin(angle) * radial1 + std::cos(angle) * radial2;
  point[planeAxis] += u * axialTravel_mm;
  return point;
}

Eigen::Vector3d ArcMove::tangentAt(double u) const {
  const int first = (planeAxis + 1) % 3;
  const int second = (planeAxis + 2) % 3;
  const double radial1 = startTip_W[first] - centre_W[first];
  const double radial2 = startTip_W[second] - centre_W[second];
  const double angle = u * sweep_rad;
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  tangent[first] = sweep_rad * (-std::sin(angle) * radial1 - std::cos(angle) * radial2);
  tangent[second] = sweep_rad * (std::cos(angle) * radial1 - std::sin(angle) * radial2);
  tangent[planeAxis] = axialTravel_mm;
  return tangent;
}

}  // namespace vmt::machining
