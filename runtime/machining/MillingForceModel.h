// MillingForceModel: mechanistic cutting forces of a helical end mill (Altintas, Manufacturing
// Automation, 2nd ed., sections 2.3-2.4).
//
// For flute j (pitch 2 pi / N) the immersion angle at height z above the tip is
//   phi_j(z) = theta + j 2 pi / N - k_beta z,   k_beta = 2 tan(beta) / D  (helix lag),
// where theta is the tool rotation angle. Where phi_j lies in an engaged interval of the slice at z,
// the chip is h = c sin(phi_j) (c = feed per tooth, negative values clamped to 0) and
//   dFt = (Ktc h + Kte) dz,  dFr = (Krc h + Kre) dz,  dFa = (Kac h + Kae) dz,
//   dFx = -dFt cos(phi) - dFr sin(phi),  dFy = dFt sin(phi) - dFr cos(phi),  dFz = dFa
// in the tool/feed frame (x feed, z tool axis, y = z x x). Summing over flutes and slices gives the
// force; the spindle torque is sum(rho dFt) with rho the cutter radius of the slice, the power is
// torque times spindle speed.
// Approximation: on the rounded corner of bull-nose and ball cutters the slice uses its local radius
// for the torque but not the lead angle kappa of the edge (the chip and the force directions are
// those of a cylindrical edge); exact for flat end mills and for the cylindrical part of all tools.
// Cost: two sin/cos pairs per call for equally spaced slices: the next slice's flute 0 follows by
// the helix-lag rotation between slices, the other flutes by a precomputed rotation of one pitch,
// so an evaluation is a few flops per flute and engaged slice, with no allocation.
#pragma once

#include <Eigen/Geometry>

#include "machining/CuttingCoefficients.h"
#include "machining/CuttingTool.h"
#include "machining/ToolEngagement.h"

namespace vmt::machining {

struct CuttingForces {
  Eigen::Vector3d force_T = Eigen::Vector3d::Zero();  ///< on the tool, in the feed frame (x feed, z axis), N
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< the same force in the world frame, N
  double torque_Nm = 0.0;                             ///< spindle torque resisting the rotation, N m
  double power_W = 0.0;                               ///< spindle cutting power, W
};

class MillingForceModel {
 public:
  MillingForceModel(const CuttingTool& tool, const CuttingCoefficients& coefficients);

  /// Forces at tool rotation angle `toolRotationAngle_rad` for chip load `feedPerTooth_mm` and
  /// spindle speed `spindleSpeed_radps` (only used for the power).
  CuttingForces evaluate(const ToolEngagement& engagement, double toolRotationAngle_rad, double feedPerTooth_mm,
                         double spindleSpeed_radps) const;

  /// Feed per tooth (mm) for a feed speed (mm/s) and spindle speed (rad/s); 0 when the spindle stands.
  double feedPerTooth(double feedSpeed_mmps, double spindleSpeed_radps) const;

  const CuttingTool& tool() const { return tool_; }
  const CuttingCoefficients& coefficients() const { return coefficients_; }

 private:
  CuttingTool tool_;
  CuttingCoefficients coefficients_;
  double helixLag_radpmm_;  // k_beta = 2 tan(beta) / D
  double pitchCos_;
  double pitchSin_;
};

}  // namespace vmt::machining
