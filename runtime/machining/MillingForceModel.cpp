// MillingForceModel: summation of the elemental edge forces (see the header for the model).
#include "machining/MillingForceModel.h"

#include <cmath>
#include <numbers>

namespace vmt::machining {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

MillingForceModel::MillingForceModel(const CuttingTool& tool, const CuttingCoefficients& coefficients)
    : tool_(tool),
      coefficients_(coefficients),
      helixLag_radpmm_(2.0 * std::tan(tool.helixAngle()) / tool.diameter()),
      pitchCos_(std::cos(kTwoPi / tool.fluteCount())),
      pitchSin_(std::sin(kTwoPi / tool.fluteCount())) {}

double MillingForceModel::feedPerTooth(double feedSpeed_mmps, double spindleSpeed_radps) const {
  if (!(std::abs(spindleSpeed_radps) > 0.0)) return 0.0;
  return feedSpeed_mmps * kTwoPi / (tool_.fluteCount() * std::abs(spindleSpeed_radps));
}

CuttingForces MillingForceModel::evaluate(const ToolEngagement& engagement, double toolRotationAngle_rad,
                                          double feedPerTooth_mm, double spindleSpeed_radps) const {
  const CuttingCoefficients& k = coefficients_;
  const int flutes = tool_.fluteCount();
  const double pitch = kTwoPi / flutes;
  double fx = 0.0, fy = 0.0, fz = 0.0, torque_Nmm = 0.0;
  // Angle of flute 0 on the previous engaged slice, and the helix-lag rotation between slices,
  // reused while the slice spacing stays the same (the usual case: equal slices).
  double previousHeight = 0.0, previousPhi = 0.0, previousCos = 1.0, previousSin = 0.0;
  double stepHeight = -1.0, stepCos = 1.0, stepSin = 0.0;
  bool havePrevious = false;
  for (const EngagementSlice& slice : engagement.slices) {
    if (slice.intervalCount == 0) continue;
    double phi, cosPhi, sinPhi;
    const double rise = slice.height_mm - previousHeight;
    if (havePrevious && std::abs(rise - stepHeight) <= 1e-12 * (1.0 + std::abs(rise))) {
      phi = previousPhi - helixLag_radpmm_ * rise;
      phi -= kTwoPi * std::floor(phi / kTwoPi);
      cosPhi = previousCos * stepCos + previousSin * stepSin;
      sinPhi = previousSin * stepCos - previousCos * stepSin;
    } else {
      phi = std::fmod(toolRotationAngle_rad - helixLag_radpmm_ * slice.height_mm, kTwoPi);
      if (phi < 0.0) phi += kTwoPi;
      cosPhi = std::cos(phi);
      sinPhi = std::sin(phi);
      if (havePrevious) {
        stepHeight = rise;
        stepCos = std::cos(helixLag_radpmm_ * rise);
        stepSin = std::sin(helixLag_radpmm_ * rise);
      }
    }
    havePrevious = true;
    previousHeight = slice.height_mm;
    previousPhi = phi;
    previousCos = cosPhi;
    previousSin = sinPhi;
    for (int flute = 0; flute < flutes; ++flute) {
      if (slice.contains(phi)) {
        const double chip = std::max(0.0, feedPerTooth_mm * sinPhi);
        const double tangential = (k.tangentialShear * chip + k.tangentialEdge) * slice.thickness_mm;
        const double radial = (k.radialShear * chip + k.radialEdge) * slice.thickness_mm;
        fx += -tangential * cosPhi - radial * sinPhi;
        fy += tangential * sinPhi - radial * cosPhi;
        fz += (k.axialShear * chip + k.axialEdge) * slice.thickness_mm;
        torque_Nmm += tangential * slice.radius_mm;
      }
      phi += pitch;
      if (phi >= kTwoPi) phi -= kTwoPi;
      const double nextCos = cosPhi * pitchCos_ - sinPhi * pitchSin_;
      sinPhi = sinPhi * pitchCos_ + cosPhi * pitchSin_;
      cosPhi = nextCos;
    }
  }
  CuttingForces result;
  result.force_T = {fx, fy, fz};
  const Eigen::Vector3d normal_W = engagement.axis_W.cross(engagement.feed_W);
  result.force_W = fx * engagement.feed_W + fy * normal_W + fz * engagement.axis_W;
  result.torque_Nm = 1e-3 * torque_Nmm;
  result.power_W = result.torque_Nm * std::abs(spindleSpeed_radps);
  return result;
}

}  // namespace vmt::machining
