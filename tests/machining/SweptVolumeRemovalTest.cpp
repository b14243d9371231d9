// Material removal against analytic volumes. Every expected value is a closed-form volume derived in
// the comment above its test (prism, half-cylinder, Pappus' centroid theorem for swept areas).
#include "machining/SweptVolumeRemoval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vmt::machining {
namespace {

constexpr double kPi = std::numbers::pi;
const Vector3 kUp = Vector3::UnitZ();

double removedVolume(const DexelWorkpiece& before, const DexelWorkpiece& after) {
  return before.volume() - after.volume();
}

// A 4 mm flat end mill cutting a 4 mm deep slot straight through a 10 mm cube removes the prism
// 4 x 4 x 10 = 160 mm^3 (the reference case). Aligned with the grid, every grid is exact.
TEST(SweptVolumeRemoval, SlotThroughCubeRemoves160) {
  for (double resolution : {0.5, 0.25, 0.1}) {
    const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, resolution);
    DexelWorkpiece workpiece = stock;
    const CuttingTool tool(ToolShape::Flat, 4.0, 3, 30.0, 20.0);
    removeLinearMove(workpiece, tool, kUp, {-5, 5, 6}, {15, 5, 6});
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(stock.gridVolume(axis) - workpiece.gridVolume(axis), 160.0, 1e-6) << "h=" << resolution << " grid " << axis;
  }
}

// The same slot with a horizontal spindle (axis +y, cutting into the y = 10 face) and with the
// tool pointing up (axis -z, cutting the bottom face): the code must not assume +z.
TEST(SweptVolumeRemoval, SlotWithOtherToolAxes) {
  const CuttingTool tool(ToolShape::Flat, 4.0, 3, 30.0, 20.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.25);
  DexelWorkpiece horizontal = stock;
  removeLinearMove(horizontal, tool, Vector3::UnitY(), {-5, 6, 5}, {15, 6, 5});
  EXPECT_NEAR(removedVolume(stock, horizontal), 160.0, 1e-6);
  DexelWorkpiece upward = stock;
  removeLinearMove(upward, tool, -Vector3::UnitZ(), {-5, 5, 4}, {15, 5, 4});
  EXPECT_NEAR(removedVolume(stock, upward), 160.0, 1e-6);
  EXPECT_THROW(removeLinearMove(upward, tool, Vector3(1, 0, 1), {0, 0, 0}, {1, 0, 0}), std::invalid_argument);
}

// Ball end mill of radius R = 3 with its centre on the top face, through a 10 mm cube: the groove
// is a half cylinder, V = (pi R^2 / 2) * 10. Dexel error is first order in h times the groove's
// surface (pi R + 2 R) * 10, so the error must shrink with h.
TEST(SweptVolumeRemoval, BallGrooveConverges) {
  const double radius = 3.0;
  const double exact = 0.5 * kPi * radius * radius * 10.0;
  double previousError = 1e9;
  for (double resolution : {0.4, 0.2, 0.1, 0.05}) {
    const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, resolution);
    DexelWorkpiece workpiece = stock;
    const CuttingTool tool(ToolShape::Ball, 2 * radius, 2, 30.0, 20.0);
    removeLinearMove(workpiece, tool, kUp, {-5, 5.013, 10 - radius}, {15, 5.013, 10 - radius});
    const double error = std::abs(removedVolume(stock, workpiece) - exact);
    EXPECT_LT(error, resolution * (kPi * radius + 2 * radius) * 10.0) << "h=" << resolution;
    EXPECT_LT(error, previousError) << "h=" << resolution;
    previousError = error;
  }
  EXPECT_LT(previousError / exact, 1e-3);
}

// Pocket: plunge 3 mm with a D = 4 flat end mill, traverse 8 mm, retract. The pocket is a stadium
// (rectangle 8 x 4 plus a disc of radius 2) times the depth: V = (32 + 4 pi) * 3.
TEST(SweptVolumeRemoval, PlungeTraverseRetractPocket) {
  const CuttingTool tool(ToolShape::Flat, 4.0, 2, 0.0, 15.0);
  const double exact = (32.0 + 4.0 * kPi) * 3.0;
  for (double resolution : {0.2, 0.1, 0.05}) {
    const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {20, 20, 10}, resolution);
    DexelWorkpiece workpiece = stock;
    removeLinearMove(workpiece, tool, kUp, {6, 10, 12}, {6, 10, 7});
    removeLinearMove(workpiece, tool, kUp, {6, 10, 7}, {14, 10, 7});
    removeLinearMove(workpiece, tool, kUp, {14, 10, 7}, {14, 10, 12});
    // Only the curved ends carry discretisation error (perimeter 4 pi, depth 3).
    EXPECT_NEAR(removedVolume(stock, workpiece), exact, resolution * 4 * kPi * 3) << "h=" << resolution;
  }
}

// Ramp with a flat end mill of radius R = 2 through a 10 mm cube, tip height z(x) = 7 - k x with
// k = 0.1, start and end far outside. At lateral offset y the lowest point of the swept solid is
// left by the rear corner of the bottom disc, z = 7 - k (x + sqrt(R^2 - y^2)). Integrating the depth
// below z = 10 over the cube: V = 20 R (10 - 7) + 100 k R + 5 pi k R^2.
TEST(SweptVolumeRemoval, FlatRampMatchesLowerEnvelope) {
  const double radius = 2.0;
  const double k = 0.1;
  const double exact = 20 * radius * 3.0 + 100 * k * radius + 5 * kPi * k * radius * radius;
  const CuttingTool tool(ToolShape::Flat, 2 * radius, 2, 0.0, 20.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.1);
  DexelWorkpiece workpiece = stock;
  removeLinearMove(workpiece, tool, kUp, {-20, 5, 7 + 20 * k}, {30, 5, 7 - 30 * k});
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 0.1 * (2 * kPi * radius) * 10.0 * 0.1);
  // The swept solid does not depend on the direction of travel.
  DexelWorkpiece reversed = stock;
  removeLinearMove(reversed, tool, kUp, {30, 5, 7 - 30 * k}, {-20, 5, 7 + 20 * k});
  EXPECT_NEAR(reversed.volume(), workpiece.volume(), 1e-6);
}

// Ramp with a ball end mill: the sphere sweeps a cylinder of radius R around the line of centres
// z_c(x) = 9 - k x, whose lower surface at lateral offset y is z_c - sqrt(1 + k^2) sqrt(R^2 - y^2).
// V = 2 R (10 (10 - 9) + 50 k) + 5 pi R^2 sqrt(1 + k^2).
TEST(SweptVolumeRemoval, BallRampMatchesInclinedCylinder) {
  const double radius = 2.0;
  const double k = 0.1;
  const double exact = 2 * radius * (10.0 + 50 * k) + 5 * kPi * radius * radius * std::sqrt(1 + k * k);
  const CuttingTool tool(ToolShape::Ball, 2 * radius, 2, 0.0, 20.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.1);
  DexelWorkpiece workpiece = stock;
  removeLinearMove(workpiece, tool, kUp, {-20, 5, 7 + 20 * k}, {30, 5, 7 - 30 * k});
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 0.1 * (kPi * radius + 2 * radius) * 10.0 * 0.2);
}

// Ramp with a bull-nose cutter (R = 3, r = 1), tip z(x) = 7 - k x as above. The tool whose axis is
// at x - u leaves z = 7 - k x + k u + lowestHeightAtRadius(sqrt(u^2 + y^2)) in column (x, y), so
// the depth below z = 10 is 3 + k x - m(y) with m(y) = min over |u| <= sqrt(R^2 - y^2) of
// k u + lowestHeightAtRadius(sqrt(u^2 + y^2)), and V = 2 R (10 * 3 + 50 k) - 10 * integral of m.
// The reference evaluates m by dense sampling and the integral by the midpoint rule.
TEST(SweptVolumeRemoval, BullNoseRampMatchesLowerEnvelope) {
  const double radius = 3.0, k = 0.1;
  const CuttingTool tool(ToolShape::BullNose, 2 * radius, 4, 30.0, 20.0, 1.0);
  constexpr int kLateral = 1200, kAlong = 4000;
  double integralOfM = 0.0;
  for (int i = 0; i < kLateral; ++i) {
    const double y = -radius + (i + 0.5) * 2 * radius / kLateral;
    const double halfWidth = std::sqrt(radius * radius - y * y);
    double m = 1e9;
    for (int j = 0; j <= kAlong; ++j) {
      const double u = -halfWidth + 2 * halfWidth * j / kAlong;
      m = std::min(m, k * u + tool.lowestHeightAtRadius(std::min(radius, std::hypot(u, y))));
    }
    integralOfM += m * 2 * radius / kLateral;
  }
  const double exact = 2 * radius * (30.0 + 50 * k) - 10.0 * integralOfM;
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.1);
  DexelWorkpiece workpiece = stock;
  removeLinearMove(workpiece, tool, kUp, {-20, 5, 7 + 20 * k}, {30, 5, 7 - 30 * k});
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 1e-3 * exact);
}

// The closed forms for flat and ball ramps against the convex search used for bull-nose cutters:
// a bull-nose cutter with r = R is a ball, with r -> 0 a flat end mill. Random ramps in all
// directions, tool axis up and down, must remove the same volume from every grid.
TEST(SweptVolumeRemoval, ClosedFormRampsAgreeWithConvexSearch) {
  const double radius = 2.5;
  const CuttingTool ball(ToolShape::Ball, 2 * radius, 2, 30.0, 12.0);
  const CuttingTool ballAsBull(ToolShape::BullNose, 2 * radius, 2, 30.0, 12.0, radius);
  const CuttingTool flat(ToolShape::Flat, 2 * radius, 2, 30.0, 12.0);
  const CuttingTool flatAsBull(ToolShape::BullNose, 2 * radius, 2, 30.0, 12.0, 1e-9);
  unsigned state = 7;
  const auto uniform = [&](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / double(1u << 24);
  };
  for (const Vector3& axis : {Vector3(Vector3::UnitZ()), Vector3(-Vector3::UnitZ())}) {
    const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {20, 20, 10}, 0.25);
    DexelWorkpiece cutByBall = stock, cutByBallAsBull = stock, cutByFlat = stock, cutByFlatAsBull = stock;
    for (int move = 0; move < 6; ++move) {
      const Vector3 from(uniform(-2, 22), uniform(-2, 22), uniform(2, 8));
      const Vector3 to(uniform(-2, 22), uniform(-2, 22), uniform(2, 8));
      removeLinearMove(cutByBall, ball, axis, from, to);
      removeLinearMove(cutByBallAsBull, ballAsBull, axis, from, to);
      removeLinearMove(cutByFlat, flat, axis, from, to);
      removeLinearMove(cutByFlatAsBull, flatAsBull, axis, from, to);
    }
    for (int grid = 0; grid < 3; ++grid) {
      EXPECT_NEAR(cutByBall.gridVolume(grid), cutByBallAsBull.gridVolume(grid), 1e-6) << "grid " << grid;
      EXPECT_NEAR(cutByFlat.gridVolume(grid), cutByFlatAsBull.gridVolume(grid), 1e-6) << "grid " << grid;
    }
    EXPECT_LT(cutByBall.volume(), stock.volume() - 100.0);
  }
}

// Circular groove with a flat end mill (R = 2) on a circle of radius 10, depth 3. Full circle:
// annulus pi ((10 + 2)^2 - (10 - 2)^2) * 3 = 240 pi. A 90 degree arc adds the two half discs at
// its ends: (2 * (pi/2) * 10 * 2 + pi 2^2) * 3 = 72 pi, in both directions of rotation.
TEST(SweptVolumeRemoval, FlatArcGrooves) {
  const CuttingTool tool(ToolShape::Flat, 4.0, 2, 0.0, 15.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.1);
  const double tolerance = 0.1 * (2 * kPi * 12 + 2 * kPi * 8) * 3 * 0.1;
  ArcMove arc;
  arc.startTip_W = {25, 15, 7};
  arc.centre_W = {15, 15, 7};
  arc.sweep_rad = 2 * kPi;
  DexelWorkpiece full = stock;
  removeArcMove(full, tool, kUp, arc);
  EXPECT_NEAR(removedVolume(stock, full), 240 * kPi, tolerance);
  for (double sweep : {0.5 * kPi, -0.5 * kPi}) {
    arc.sweep_rad = sweep;
    DexelWorkpiece quarter = stock;
    removeArcMove(quarter, tool, kUp, arc);
    EXPECT_NEAR(removedVolume(stock, quarter), 72 * kPi, tolerance) << "sweep " << sweep;
  }
}

// Ball end mill (R = 2) with its centre on the top face along a 270 degree arc of radius 8: by
// Pappus the swept half disc gives (3 pi / 2) * 8 * (pi R^2 / 2), and each end adds a quarter
// sphere, (1/4)(4/3) pi R^3.
TEST(SweptVolumeRemoval, BallArcGrooveFollowsPappus) {
  const double radius = 2.0;
  const double exact = 1.5 * kPi * 8.0 * 0.5 * kPi * radius * radius + 2.0 * kPi * radius * radius * radius / 3.0;
  const CuttingTool tool(ToolShape::Ball, 2 * radius, 2, 0.0, 15.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.1);
  DexelWorkpiece workpiece = stock;
  ArcMove arc;
  arc.startTip_W = {23, 15, 10 - radius};
  arc.centre_W = {15, 15, 0};
  arc.sweep_rad = -1.5 * kPi;
  removeArcMove(workpiece, tool, kUp, arc);
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 0.01 * exact);
}

// A bull-nose cutter (R = 3, r = 1) slotting 4 mm deep: section = rectangle 6 x 4 minus the two
// corner fillets, each a square r^2 minus a quarter disc: A = 24 - 2 (1 - pi/4); V = A * 10.
TEST(SweptVolumeRemoval, BullNoseSlotKeepsItsFillets) {
  const double exact = (24.0 - 2.0 * (1.0 - kPi / 4.0)) * 10.0;
  const CuttingTool tool(ToolShape::BullNose, 6.0, 4, 30.0, 20.0, 1.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.05);
  DexelWorkpiece workpiece = stock;
  removeLinearMove(workpiece, tool, kUp, {-5, 5, 6}, {15, 5, 6});
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 0.05 * 2 * (4.0 + 0.5 * kPi) * 10.0 * 0.2);
}

// One full turn of a flat end mill (R = 2) on a helix of radius Rc = 8 descending p = 2 mm from the
// top face. A point at radius r and angle phi past the start is under the cutter for the turn
// fractions within alpha(r) = acos((Rc^2 + r^2 - R^2) / (2 Rc r)) of phi / 2 pi, and ends at the
// depth of the last of them: p for phi <= alpha or phi >= 2 pi - alpha, p (phi + alpha) / 2 pi in
// between. Integrating over phi: V = p * integral over r in [Rc - R, Rc + R] of
// r (pi + 2 alpha - alpha^2 / pi) dr, evaluated by the midpoint rule.
TEST(SweptVolumeRemoval, FlatHelixMatchesItsDepthIntegral) {
  const double arcRadius = 8.0, radius = 2.0, pitch = 2.0;
  constexpr int kSteps = 20000;
  double exact = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double r = arcRadius - radius + (i + 0.5) * 2 * radius / kSteps;
    const double alpha =
        std::acos(std::clamp((arcRadius * arcRadius + r * r - radius * radius) / (2 * arcRadius * r), -1.0, 1.0));
    exact += pitch * r * (kPi + 2 * alpha - alpha * alpha / kPi) * 2 * radius / kSteps;
  }
  const CuttingTool tool(ToolShape::Flat, 2 * radius, 2, 0.0, 15.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.1);
  DexelWorkpiece workpiece = stock;
  ArcMove helix;
  helix.startTip_W = {15 + arcRadius, 15, 10};
  helix.centre_W = {15, 15, 0};
  helix.sweep_rad = 2 * kPi;
  helix.axialTravel_mm = -pitch;
  removeArcMove(workpiece, tool, kUp, helix);
  EXPECT_NEAR(removedVolume(stock, workpiece), exact, 2e-3 * exact);
}

// The flat-helix sweep is the limit of ever finer chords (each removed exactly as a ramp); with
// 800 chords (sagitta 0.06 um) every grid agrees to 1e-3 mm^3.
TEST(SweptVolumeRemoval, FlatHelixIsTheLimitOfChords) {
  const CuttingTool tool(ToolShape::Flat, 4.0, 2, 0.0, 15.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.2);
  DexelWorkpiece exact = stock, chorded = stock;
  ArcMove helix;
  helix.startTip_W = {23, 15, 10};
  helix.centre_W = {15, 15, 0};
  helix.sweep_rad = -2 * kPi;
  helix.axialTravel_mm = -2.0;
  removeArcMove(exact, tool, kUp, helix);
  constexpr int kChords = 800;
  for (int k = 0; k < kChords; ++k)
    removeLinearMove(chorded, tool, kUp, helix.pointAt(double(k) / kChords), helix.pointAt(double(k + 1) / kChords));
  for (int grid = 0; grid < 3; ++grid) EXPECT_NEAR(exact.gridVolume(grid), chorded.gridVolume(grid), 1e-3) << "grid " << grid;
}

// A helical arc (ramp down 2 mm along a full circle, then a flat circle at the bottom) removes the
// same annulus as the flat circle alone at the bottom depth: the helix lies entirely above it.
TEST(SweptVolumeRemoval, HelixThenCircleEqualsAnnulus) {
  const CuttingTool tool(ToolShape::Flat, 4.0, 2, 0.0, 15.0);
  const DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.2);
  DexelWorkpiece workpiece = stock;
  ArcMove arc;
  arc.startTip_W = {25, 15, 9};
  arc.centre_W = {15, 15, 0};
  arc.sweep_rad = 2 * kPi;
  arc.axialTravel_mm = -2.0;
  removeArcMove(workpiece, tool, kUp, arc);
  arc.startTip_W = {25, 15, 7};
  arc.axialTravel_mm = 0.0;
  removeArcMove(workpiece, tool, kUp, arc);
  EXPECT_NEAR(removedVolume(stock, workpiece), 240 * kPi, 0.2 * (2 * kPi * 20) * 3 * 0.1);
}

}  // namespace
}  // namespace vmt::machining
