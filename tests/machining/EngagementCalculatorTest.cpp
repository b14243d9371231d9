// Tool-workpiece engagement from the dexel model against the analytic immersion angles of
// Altintas, Manufacturing Automation (2nd ed.), section 2.3: up milling of radial depth ae engages
// [0, acos(1 - 2 ae / D)], down milling [pi - acos(1 - 2 ae / D), pi], a slot [0, pi].
#include "machining/EngagementCalculator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "machining/SweptVolumeRemoval.h"

namespace vmt::machining {
namespace {

constexpr double kPi = std::numbers::pi;

/// Engaged arcs of one slice as (entry, exit) with an arc across phi = 0 given a negative entry.
std::vector<AngleInterval> unwrapped(const EngagementSlice& slice) {
  std::vector<AngleInterval> arcs(slice.intervals.begin(), slice.intervals.begin() + slice.intervalCount);
  std::sort(arcs.begin(), arcs.end(), [](const AngleInterval& a, const AngleInterval& b) { return a.entry < b.entry; });
  if (arcs.size() >= 2 && arcs.front().entry == 0.0 && arcs.back().exit == 2 * kPi) {
    arcs.front().entry = arcs.back().entry - 2 * kPi;
    arcs.pop_back();
  }
  return arcs;
}

/// Removes the straight move from -> to, then computes the engagement at `to` with that feed.
ToolEngagement cutAndEngage(DexelWorkpiece& workpiece, const CuttingTool& tool, const Vector3& axis,
                            const Vector3& from, const Vector3& to) {
  removeLinearMove(workpiece, tool, axis, from, to);
  const EngagementCalculator calculator(tool, EngagementSettings{});
  ToolEngagement engagement = calculator.makeEngagement();
  calculator.compute(workpiece, ToolPose{to, axis}, to - from, engagement);
  return engagement;
}

/// Cuts from outside the stock to x = 30 along +x at y = 20, tip at z = 2 (8 mm below the top).
ToolEngagement engagementAfterCut(const CuttingTool& tool, const Vector3& stockMin, const Vector3& stockMax,
                                  double resolution) {
  DexelWorkpiece workpiece = DexelWorkpiece::box(stockMin, stockMax, resolution);
  return cutAndEngage(workpiece, tool, Vector3::UnitZ(), {-10, 20, 2}, {30, 20, 2});
}

/// Every slice below `depth` engages exactly [entry, exit], within `angularResolution_mm` / rho
/// (a sample may fall on the wrong side of a wall by half a cell, h / (2 rho), and the probe ray's
/// offset adds as much again: 1.5 h covers both); slices above see nothing.
void expectSingleArc(const ToolEngagement& engagement, double depth, double entry, double exit,
                     double angularResolution_mm, const std::string& label) {
  for (const EngagementSlice& slice : engagement.slices) {
    const std::vector<AngleInterval> arcs = unwrapped(slice);
    if (slice.height_mm > depth) {
      EXPECT_TRUE(arcs.empty()) << label << " above the stock at h=" << slice.height_mm;
      continue;
    }
    const double tolerance = angularResolution_mm / slice.radius_mm;
    ASSERT_EQ(arcs.size(), 1u) << label << " h=" << slice.height_mm;
    EXPECT_NEAR(arcs[0].entry, entry, tolerance) << label << " entry, h=" << slice.height_mm;
    EXPECT_NEAR(arcs[0].exit, exit, tolerance) << label << " exit, h=" << slice.height_mm;
  }
}

TEST(EngagementCalculator, UpAndDownMillingImmersionAngles) {
  const double resolution = 0.1;
  const double radius = 5.0;
  for (double helix : {0.0, 30.0}) {
    const CuttingTool tool(ToolShape::Flat, 2 * radius, 3, helix, 20.0);
    for (double fraction : {0.25, 0.5, 0.75}) {
      const double ae = fraction * 2 * radius;
      const double swept = std::acos(1.0 - 2.0 * ae / (2 * radius));
      const std::string label = "ae/D=" + std::to_string(fraction) + " helix=" + std::to_string(helix);
      // Up milling: the material is on the +y side (phi = 0 points along axis x feed = +y).
      expectSingleArc(engagementAfterCut(tool, {0, 20 + radius - ae, 0}, {60, 40, 10}, resolution), 8.0, 0.0, swept,
                      1.5 * resolution, "up " + label);
      expectSingleArc(engagementAfterCut(tool, {0, 0, 0}, {60, 20 - radius + ae, 10}, resolution), 8.0, kPi - swept,
                      kPi, 1.5 * resolution, "down " + label);
    }
  }
}

TEST(EngagementCalculator, SlotEngagesHalfTheCircle) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 4, 45.0, 20.0);
  expectSingleArc(engagementAfterCut(tool, {0, 0, 0}, {60, 40, 10}, 0.1), 8.0, 0.0, kPi, 1.5 * 0.1, "slot");
}

// Nothing assumes the feed along +x or the axis along +z. Feed along +y: phi = 0 points along
// axis x feed = -x, so up milling of ae has its material at x <= x_c - R + ae. Horizontal spindle
// (axis +y, cutting into the y = 40 face 8 mm deep) slotting along +x engages [0, pi].
TEST(EngagementCalculator, OtherFeedDirectionsAndToolAxes) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 3, 30.0, 20.0);
  const double ae = 2.5;
  DexelWorkpiece alongY = DexelWorkpiece::box({0, 0, 0}, {30 - 5 + ae, 60, 10}, 0.1);
  expectSingleArc(cutAndEngage(alongY, tool, Vector3::UnitZ(), {30, -10, 2}, {30, 30, 2}), 8.0, 0.0,
                  std::acos(1.0 - 2.0 * ae / 10.0), 1.5 * 0.1, "feed +y");
  DexelWorkpiece horizontal = DexelWorkpiece::box({0, 0, 0}, {60, 40, 40}, 0.1);
  expectSingleArc(cutAndEngage(horizontal, tool, Vector3::UnitY(), {-10, 32, 20}, {30, 32, 20}), 8.0, 0.0, kPi,
                  1.5 * 0.1, "horizontal spindle");
}

// Ball and bull-nose cutters slotting 3 mm deep: on every slice below the top face the slot
// engages [0, pi] at the slice's own radius; slices above it see nothing.
TEST(EngagementCalculator, RoundedCuttersSlot) {
  const CuttingTool ball(ToolShape::Ball, 10.0, 2, 30.0, 20.0);
  const CuttingTool bull(ToolShape::BullNose, 10.0, 4, 30.0, 20.0, 2.0);
  for (const CuttingTool& tool : {ball, bull}) {
    DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {60, 40, 10}, 0.1);
    expectSingleArc(cutAndEngage(workpiece, tool, Vector3::UnitZ(), {-10, 20, 7}, {30, 20, 7}), 3.0, 0.0, kPi,
                    1.5 * 0.1, tool.describe());
  }
}

// Cutting across an existing 4 mm slot with a 10 mm cutter: two walls at y = 20 +- 2 give two arcs,
// [0, acos(2/5)] and [pi - acos(2/5), pi].
TEST(EngagementCalculator, SeveralArcsPerSlice) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 2, 30.0, 20.0);
  DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {60, 40, 10}, 0.1);
  const CuttingTool slotter(ToolShape::Flat, 4.0, 2, 30.0, 20.0);
  removeLinearMove(workpiece, slotter, Vector3::UnitZ(), {-10, 20, 2}, {70, 20, 2});
  const ToolEngagement engagement = cutAndEngage(workpiece, tool, Vector3::UnitZ(), {-10, 20, 2}, {30, 20, 2});
  const double wall = std::acos(2.0 / 5.0);
  const double tolerance = 1.5 * 0.1 / 5.0;
  const std::vector<AngleInterval> arcs = unwrapped(engagement.slices[5]);
  ASSERT_EQ(arcs.size(), 2u);
  EXPECT_NEAR(arcs[0].entry, 0.0, tolerance);
  EXPECT_NEAR(arcs[0].exit, wall, tolerance);
  EXPECT_NEAR(arcs[1].entry, kPi - wall, tolerance);
  EXPECT_NEAR(arcs[1].exit, kPi, tolerance);
}

TEST(EngagementCalculator, RejectsBadSettings) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 2, 30.0, 20.0);
  EXPECT_THROW(EngagementCalculator(tool, EngagementSettings{0, 360, 8}), std::invalid_argument);
  EXPECT_THROW(EngagementCalculator(tool, EngagementSettings{10, 2, 8}), std::invalid_argument);
}

}  // namespace
}  // namespace vmt::machining
