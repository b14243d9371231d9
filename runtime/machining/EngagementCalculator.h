// EngagementCalculator: tool-workpiece engagement (TWE) from the dexel model.
//
// After the material swept up to the current pose has been removed, the material touching the
// cutter is exactly what lies just outside its surface. For each axial slice the calculator samples
// the cutting circle at M equally spaced immersion angles, asks the dexel model whether each point is
// in material, turns runs of engaged samples into intervals and refines every entry/exit angle by
// bisection between its two samples. A probe follows the transverse ray nearest to its point to
// where the ray crosses the cutter circle (radius rho + kOutwardOffset_mm), on the row of rays
// nearest to the slice: the removal ended that ray exactly on this circle in front of the cutter,
// so the cutter's own surface is never mistaken for material, and a wall is located along a ray
// (exact) rather than between rays. The angular error is about h / (2 rho) at worst.
// The tool axis must be parallel to a grid axis, as for the removal.
// The calculator is the constant model; it fills a ToolEngagement allocated once by makeEngagement.
#pragma once

#include "machining/CuttingTool.h"
#include "machining/DexelWorkpiece.h"
#include "machining/ToolEngagement.h"
#include "machining/ToolPose.h"

namespace vmt::machining {

struct EngagementSettings {
  int sliceCount = 40;        ///< axial slices over the flute length
  int angularSamples = 360;   ///< samples of the cutting circle per slice
  int refinementSteps = 8;    ///< bisection steps per entry / exit angle

  /// @throws std::invalid_argument naming the bad field.
  void validate() const;
};

class EngagementCalculator {
 public:
  /// Distance (mm) outside the cutter surface at which material is probed.
  static constexpr double kOutwardOffset_mm = 1e-6;

  EngagementCalculator(const CuttingTool& tool, const EngagementSettings& settings);

  /// An engagement with the slices of this calculator and no contact.
  ToolEngagement makeEngagement() const;

  /// Fills `engagement` (from makeEngagement) for the cutter at `pose` moving along feed_W
  /// (projected perpendicular to the axis; if that is zero the previous feed direction is kept).
  void compute(const DexelWorkpiece& workpiece, const ToolPose& pose, const Vector3& feed_W,
               ToolEngagement& engagement) const;

 private:
  CuttingTool tool_;
  EngagementSettings settings_;
};

}  // namespace vmt::machining
