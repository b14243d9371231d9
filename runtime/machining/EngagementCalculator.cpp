// EngagementCalculator: sampling and refinement of the engaged arcs (see the header).
#include "machining/EngagementCalculator.h"

#include "machining/SweptVolumeRemoval.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vmt::machining {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Probes the material on one slice's cutting circle. The circle lies in the plane of a row of
/// transverse rays; a probe at angle phi follows the ray nearest to the circle point (the grid
/// closest to the radial direction, snapped to its cell) to where that ray crosses the circle, so
/// the probe is exactly on the cutter's own surface: the swept solid ends there in front of the
/// cutter and goes beyond it behind.
struct CircleProbe {
  const DexelWorkpiece& workpiece;
  int toolAxis;
  Vector3 centre_W;
  Vector3 feed_W;
  Vector3 normal_W;  // axis x feed: the direction of phi = 0
  double radius;

  double snapToRayCentre(int axis, double coordinate) const {
    const double h = workpiece.resolution();
    const double origin = workpiece.domainMin()[axis] + 0.5 * h;
    return origin + std::round((coordinate - origin) / h) * h;
  }
  bool inMaterial(double phi) const {
    const Vector3 radial_W = std::sin(phi) * feed_W + std::cos(phi) * normal_W;
    int rayAxis = 0;
    radial_W.cwiseAbs().maxCoeff(&rayAxis);
    const int otherAxis = 3 - rayAxis - toolAxis;
    Vector3 point_W = centre_W + radius * radial_W;
    const double snapped = snapToRayCentre(otherAxis, point_W[otherAxis]);
    const double offset = snapped - centre_W[otherAxis];
    if (offset * offset < radius * radius) {
      point_W[otherAxis] = snapped;
      point_W[rayAxis] = centre_W[rayAxis] + std::copysign(std::sqrt(radius * radius - offset * offset), radial_W[rayAxis]);
    }
    return workpiece.containsMaterial(point_W, rayAxis);
  }
  /// Angle between a sample in material and one outside, found by bisection.
  double boundary(double inside, double outside, int steps) const {
    for (int step = 0; step < steps; ++step) {
      const double middle = 0.5 * (inside + outside);
      (inMaterial(middle) ? inside : outside) = middle;
    }
    return 0.5 * (inside + outside);
  }
};

void addInterval(EngagementSlice& slice, double entry, double exit) {
  if (slice.intervalCount < EngagementSlice::kMaxIntervals) {
    slice.intervals[slice.intervalCount++] = {entry, exit};
  } else {
    // Out of room: widen the last interval rather than drop contact.
    slice.intervals[slice.intervalCount - 1].exit = exit;
  }
}
}  // namespace

void EngagementSettings::validate() const {
  if (sliceCount < 1 || sliceCount > 10000) throw std::invalid_argument("engagement slice count must be in 1..10000");
  if (angularSamples < 8 || angularSamples > 100000)
    throw std::invalid_argument("engagement angular samples must be in 8..100000");
  if (refinementSteps < 0 || refinementSteps > 40) throw std::invalid_argument("refinement steps must be in 0..40");
}

EngagementCalculator::EngagementCalculator(const CuttingTool& tool, const EngagementSettings& settings)
    : tool_(tool), settings_(settings) {
  settings.validate();
}

ToolEngagement EngagementCalculator::makeEngagement() const {
  return ToolEngagement::slicedAlong(settings_.sliceCount, tool_.fluteLength(),
                                     [&](double height) { return tool_.profileRadius(height); });
}

void EngagementCalculator::compute(const DexelWorkpiece& workpiece, const ToolPose& pose, const Vector3& feed_W,
                                   ToolEngagement& engagement) const {
  const Vector3 axis_W = pose.axis_W.normalized();
  const Vector3 planarFeed = feed_W - feed_W.dot(axis_W) * axis_W;
  engagement.axis_W = axis_W;
  if (planarFeed.norm() > 1e-12) engagement.feed_W = planarFeed.normalized();
  else engagement.feed_W = (engagement.feed_W - engagement.feed_W.dot(axis_W) * axis_W).normalized();
  const Vector3 normal_W = axis_W.cross(engagement.feed_W);
  const int samples = settings_.angularSamples;
  const double step = kTwoPi / samples;
  const double resolution = workpiece.resolution();
  const Vector3 margin = Vector3::Constant(tool_.radius() + resolution);
  int toolAxisSign = 1;
  const int toolAxis = gridAxisOfToolAxis(axis_W, &toolAxisSign);

  for (EngagementSlice& slice : engagement.slices) {
    slice.intervalCount = 0;
    const Vector3 centre_W = pose.p_WTip + slice.height_mm * axis_W;
    // Slices outside the stock's box cannot touch material.
    if (((centre_W + margin).array() < workpiece.domainMin().array()).any() ||
        ((centre_W - margin).array() > workpiece.domainMax().array()).any())
      continue;
    // Probe on the nearest row of transverse rays (rays of the grids perpendicular to the axis).
    const double row = workpiece.domainMin()[toolAxis] +
                       (std::round((centre_W[toolAxis] - workpiece.domainMin()[toolAxis]) / resolution - 0.5) + 0.5) *
                           resolution;
    const double rowHeight = toolAxisSign * (row - pose.p_WTip[toolAxis]);
    const double probeHeight = rowHeight >= 0.0 && rowHeight <= tool_.fluteLength() ? rowHeight : slice.height_mm;
    const CircleProbe probe{workpiece, toolAxis, pose.p_WTip + probeHeight * axis_W, engagement.feed_W, normal_W,
                            tool_.profileRadius(probeHeight) + kOutwardOffset_mm};
    // Start the scan just after a sample outside material, so that no run wraps past 2 pi.
    int start = -1;
    for (int s = 0; s < samples && start < 0; ++s)
      if (!probe.inMaterial(s * step)) start = s;
    if (start < 0) {
      slice.intervals[0] = {0.0, kTwoPi};
      slice.intervalCount = 1;
      continue;
    }
    bool inRun = false;
    double entry = 0.0;
    for (int offset = 1; offset <= samples; ++offset) {
      const double previous = (start + offset - 1) * step;
      const double angle = (start + offset) * step;
      const bool engaged = offset < samples && probe.inMaterial(angle);
      if (engaged && !inRun) {
        entry = probe.boundary(angle, previous, settings_.refinementSteps);
        inRun = true;
      } else if (!engaged && inRun) {
        const double exit = probe.boundary(previous, angle, settings_.refinementSteps);
        inRun = false;
        // Angles so far run from start*step up to start*step + 2 pi; fold into [0, 2 pi).
        const double foldedEntry = entry >= kTwoPi ? entry - kTwoPi : entry;
        const double foldedExit = exit >= kTwoPi ? exit - kTwoPi : exit;
        if (foldedEntry <= foldedExit) {
          addInterval(slice, foldedEntry, foldedExit);
        } else {
          addInterval(slice, 0.0, foldedExit);
          addInterval(slice, foldedEntry, kTwoPi);
        }
      }
    }
  }
}

}  // namespace vmt::machining
