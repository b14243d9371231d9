// CuttingTool: the geometry of a milling cutter as a convex solid of revolution.
//
// Flat, bull-nose and ball end mills are one family: a cylinder of radius R = D/2 whose bottom edge
// is rounded by a torus of corner radius r (r = 0: flat, 0 < r < R: bull-nose, r = R: ball). The
// cutter is described in its own frame by its profile rho(h), the radius at height h above the tip
// along the tool axis, for 0 <= h <= fluteLength. Everything the removal and engagement code needs
// is the profile and its inverse (the lowest height reached at a radial distance), both closed
// forms. The profile is concave, so the solid is convex: this is what makes the swept volume of a
// straight move convex and its intersection with a dexel ray a single interval.
// Only the fluted part cuts: the shank above fluteLength is not modelled (no holder collision).
#pragma once

#include <string>

namespace vmt::machining {

enum class ToolShape { Flat, BullNose, Ball };

class CuttingTool {
 public:
  /// @param diameter_mm D > 0; @param cornerRadius_mm r in [0, D/2] (ignored for Flat and Ball);
  /// @param helixAngle_deg beta in [0, 80); @param fluteLength_mm > 0.
  /// @throws std::invalid_argument with a message naming the bad parameter.
  CuttingTool(ToolShape shape, double diameter_mm, int fluteCount, double helixAngle_deg,
              double fluteLength_mm, double cornerRadius_mm = 0.0);

  ToolShape shape() const { return shape_; }
  double diameter() const { return 2.0 * radius_; }          ///< mm
  double radius() const { return radius_; }                  ///< mm
  double cornerRadius() const { return cornerRadius_; }      ///< mm
  int fluteCount() const { return fluteCount_; }
  double helixAngle() const { return helixAngle_; }          ///< rad
  double fluteLength() const { return fluteLength_; }        ///< mm

  /// Radius of the cutter at height h above the tip (mm), for 0 <= h <= fluteLength; clamps h.
  double profileRadius(double height_mm) const;
  /// Lowest height (mm) of the cutter surface at radial distance delta <= R from the axis;
  /// the inverse of profileRadius on the rounded corner, 0 on the flat bottom.
  double lowestHeightAtRadius(double radialDistance_mm) const;

  /// Short human description, e.g. "bull D=10 r=1 z=3 helix=30deg L=25".
  std::string describe() const;

 private:
  ToolShape shape_;
  double radius_;
  double cornerRadius_;
  int fluteCount_;
  double helixAngle_;
  double fluteLength_;
};

}  // namespace vmt::machining
