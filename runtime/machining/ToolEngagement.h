// ToolEngagement: the tool-workpiece engagement (TWE) of one cutter pose.
//
// The cutter is cut into axial slices; for each slice the angular intervals of the cutting circle
// that are in contact with material. Angles are immersion angles phi in the Altintas convention:
// measured in the plane perpendicular to the tool axis from the frame's y axis (axis x feed),
// clockwise seen from the shank, so that a point of the cutting circle is
//   p(phi) = centre + radius (sin(phi) feed + cos(phi) (axis x feed)).
// Up milling of a radial depth ae engages [0, acos(1 - 2 ae / D)], a slot [0, pi].
// The slices are allocated once (their count is fixed by the EngagementCalculator or the test that
// fills them); recomputing an engagement overwrites them in place.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace vmt::machining {

/// Engaged angles [entry, exit], 0 <= entry < exit <= 2 pi (rad). An engagement across phi = 0 is
/// stored as two intervals.
struct AngleInterval {
  double entry = 0.0;
  double exit = 0.0;
};

struct EngagementSlice {
  static constexpr int kMaxIntervals = 8;
  double height_mm = 0.0;     ///< slice centre above the tool tip
  double thickness_mm = 0.0;  ///< axial extent dz
  double radius_mm = 0.0;     ///< cutter radius at height_mm
  int intervalCount = 0;
  std::array<AngleInterval, kMaxIntervals> intervals{};

  bool contains(double phi) const {
    for (int k = 0; k < intervalCount; ++k)
      if (phi >= intervals[k].entry && phi <= intervals[k].exit) return true;
    return false;
  }
};

struct ToolEngagement {
  std::vector<EngagementSlice> slices;
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  ///< tool axis when computed
  Eigen::Vector3d feed_W = Eigen::Vector3d::UnitX();  ///< unit feed direction, perpendicular to axis_W

  /// Slices of equal thickness covering [0, cutLength] above the tip, with the given radii
  /// function of height; no intervals.
  template <class RadiusAtHeight>
  static ToolEngagement slicedAlong(int sliceCount, double cutLength_mm, const RadiusAtHeight& radiusAt) {
    ToolEngagement engagement;
    engagement.slices.resize(sliceCount);
    const double thickness = cutLength_mm / sliceCount;
    for (int k = 0; k < sliceCount; ++k) {
      EngagementSlice& slice = engagement.slices[k];
      slice.thickness_mm = thickness;
      slice.height_mm = (k + 0.5) * thickness;
      slice.radius_mm = radiusAt(slice.height_mm);
    }
    return engagement;
  }
};

}  // namespace vmt::machining
