// Milling forces against the closed forms of Altintas, Manufacturing Automation (2nd ed.),
// section 2.3: instantaneous forces of a straight tooth and average forces per revolution.
// Coefficients: Al7075-T6 from Chinese J. Mech. Eng. 34 (2021), doi 10.1186/s10033-021-00536-9.
#include "machining/MillingForceModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vmt::machining {
namespace {

constexpr double kPi = std::numbers::pi;

ToolEngagement fullDepthEngagement(const CuttingTool& tool, double depth, double entry, double exit) {
  ToolEngagement engagement = ToolEngagement::slicedAlong(40, depth, [&](double) { return tool.radius(); });
  for (EngagementSlice& slice : engagement.slices) {
    slice.intervals[0] = {entry, exit};
    slice.intervalCount = 1;
  }
  return engagement;
}

// Mean over one revolution, by averaging 7200 equally spaced rotation angles.
Eigen::Vector3d averageForce(const MillingForceModel& model, const ToolEngagement& engagement, double chip) {
  constexpr int kSamples = 7200;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int s = 0; s < kSamples; ++s) sum += model.evaluate(engagement, 2 * kPi * s / kSamples, chip, 0.0).force_T;
  return sum / kSamples;
}

// Altintas eq. (2.27): average forces per revolution with the full axial depth a engaged.
Eigen::Vector3d closedFormAverage(const CuttingCoefficients& k, int flutes, double a, double c, double start,
                                  double exit) {
  const auto bracket = [&](auto f) { return f(exit) - f(start); };
  const double shear = flutes * a * c / (8 * kPi);
  const double edge = flutes * a / (2 * kPi);
  const double fx = shear * bracket([&](double p) { return k.tangentialShear * std::cos(2 * p) - k.radialShear * (2 * p - std::sin(2 * p)); }) +
                    edge * bracket([&](double p) { return -k.tangentialEdge * std::sin(p) + k.radialEdge * std::cos(p); });
  const double fy = shear * bracket([&](double p) { return k.tangentialShear * (2 * p - std::sin(2 * p)) + k.radialShear * std::cos(2 * p); }) -
                    edge * bracket([&](double p) { return k.tangentialEdge * std::cos(p) + k.radialEdge * std::sin(p); });
  const double fz = edge * bracket([&](double p) { return -k.axialShear * c * std::cos(p) + k.axialEdge * p; });
  return {fx, fy, fz};
}

struct Immersion {
  const char* name;
  double start;
  double exit;
};

TEST(MillingForceModel, AverageForcesMatchClosedFormForAnyHelix) {
  const CuttingCoefficients& al7075 = findCuttingCoefficients("Al7075-T6");
  const double diameter = 10.0, depth = 5.0, chip = 0.1;
  const double halfImmersion = std::acos(1.0 - 2.0 * 5.0 / diameter);  // ae = D/2
  const Immersion immersions[] = {{"slot", 0.0, kPi},
                                  {"half up", 0.0, halfImmersion},
                                  {"half down", kPi - halfImmersion, kPi},
                                  {"quarter up", 0.0, std::acos(1.0 - 2.0 * 2.5 / diameter)}};
  for (double helix : {0.0, 30.0, 45.0}) {
    const CuttingTool tool(ToolShape::Flat, diameter, 3, helix, 20.0);
    const MillingForceModel model(tool, al7075);
    for (const Immersion& immersion : immersions) {
      const Eigen::Vector3d expected = closedFormAverage(al7075, 3, depth, chip, immersion.start, immersion.exit);
      const Eigen::Vector3d actual = averageForce(model, fullDepthEngagement(tool, depth, immersion.start, immersion.exit), chip);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], 2e-3 * expected.norm()) << immersion.name << " helix " << helix << " axis " << i;
    }
  }
}

// One straight tooth at phi = 60 deg in a slot: h = c sin(phi), Ft = (Ktc h + Kte) a, ...,
// Fx = -Ft cos(phi) - Fr sin(phi), Fy = Ft sin(phi) - Fr cos(phi), Fz = Fa; T = (D/2) Ft.
TEST(MillingForceModel, SingleStraightToothInstantaneousForce) {
  const CuttingCoefficients& k = findCuttingCoefficients("al7075-t6");
  const CuttingTool tool(ToolShape::Flat, 12.0, 1, 0.0, 20.0);
  const MillingForceModel model(tool, k);
  const double depth = 4.0, chip = 0.08, phi = kPi / 3, spindle = 800.0;
  const ToolEngagement slot = fullDepthEngagement(tool, depth, 0.0, kPi);
  const CuttingForces forces = model.evaluate(slot, phi, chip, spindle);
  const double h = chip * std::sin(phi);
  const double ft = (k.tangentialShear * h + k.tangentialEdge) * depth;
  const double fr = (k.radialShear * h + k.radialEdge) * depth;
  const double fa = (k.axialShear * h + k.axialEdge) * depth;
  EXPECT_NEAR(forces.force_T.x(), -ft * std::cos(phi) - fr * std::sin(phi), 1e-9 * ft);
  EXPECT_NEAR(forces.force_T.y(), ft * std::sin(phi) - fr * std::cos(phi), 1e-9 * ft);
  EXPECT_NEAR(forces.force_T.z(), fa, 1e-9 * ft);
  EXPECT_NEAR(forces.torque_Nm, 6.0 * ft * 1e-3, 1e-12 * ft);
  EXPECT_NEAR(forces.power_W, forces.torque_Nm * spindle, 1e-9);
  // Outside the engagement (phi = 240 deg) there is no force.
  EXPECT_EQ(model.evaluate(slot, 4 * kPi / 3, chip, spindle).force_T.norm(), 0.0);
}

// Instantaneous force of a helical cutter, summed directly from the elemental forces with
// phi_j(z) = theta + j 2 pi / N - (2 tan(beta) / D) z, over an engagement with a gap in the slices.
TEST(MillingForceModel, HelicalInstantaneousForceFollowsTheLag) {
  const CuttingCoefficients& k = findCuttingCoefficients("Al7075-T6");
  const CuttingTool tool(ToolShape::Flat, 10.0, 3, 40.0, 20.0);
  const MillingForceModel model(tool, k);
  ToolEngagement engagement = ToolEngagement::slicedAlong(40, 20.0, [](double) { return 5.0; });
  for (int s = 0; s < 40; ++s) {
    if (s >= 10 && s < 15) continue;
    engagement.slices[s].intervals[0] = {0.3, 2.5};
    engagement.slices[s].intervalCount = 1;
  }
  const double chip = 0.07, lag = 2 * std::tan(40.0 * kPi / 180) / 10.0;
  for (double theta : {0.0, 1.3, 4.0, 11.0}) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (const EngagementSlice& slice : engagement.slices) {
      if (slice.intervalCount == 0) continue;
      for (int j = 0; j < 3; ++j) {
        const double phi = std::fmod(std::fmod(theta + j * 2 * kPi / 3 - lag * slice.height_mm, 2 * kPi) + 2 * kPi, 2 * kPi);
        if (phi < 0.3 || phi > 2.5) continue;
        const double h = chip * std::sin(phi);
        const double ft = (k.tangentialShear * h + k.tangentialEdge) * slice.thickness_mm;
        const double fr = (k.radialShear * h + k.radialEdge) * slice.thickness_mm;
        expected += Eigen::Vector3d(-ft * std::cos(phi) - fr * std::sin(phi), ft * std::sin(phi) - fr * std::cos(phi),
                                    (k.axialShear * h + k.axialEdge) * slice.thickness_mm);
      }
    }
    const Eigen::Vector3d actual = model.evaluate(engagement, theta, chip, 0.0).force_T;
    EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-9 * expected.norm()) << "theta " << theta;
  }
}

// With the feed along world +y and the axis +z, the frame's y axis (axis x feed) is world -x.
TEST(MillingForceModel, WorldFrameFollowsTheFeedDirection) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 2, 30.0, 20.0);
  const MillingForceModel model(tool, findCuttingCoefficients("Al6082-T6"));
  ToolEngagement engagement = fullDepthEngagement(tool, 3.0, 0.0, kPi);
  engagement.feed_W = Eigen::Vector3d::UnitY();
  const CuttingForces forces = model.evaluate(engagement, 1.0, 0.1, 0.0);
  EXPECT_NEAR(forces.force_W.x(), -forces.force_T.y(), 1e-9);
  EXPECT_NEAR(forces.force_W.y(), forces.force_T.x(), 1e-9);
  EXPECT_NEAR(forces.force_W.z(), forces.force_T.z(), 1e-9);
}

// Feed per tooth c = f / (N n): 1200 mm/min at 10000 rpm with 3 flutes is 0.04 mm.
TEST(MillingForceModel, FeedPerTooth) {
  const MillingForceModel model(CuttingTool(ToolShape::Flat, 10.0, 3, 30.0, 20.0), findCuttingCoefficients("Al7075-T6"));
  EXPECT_NEAR(model.feedPerTooth(1200.0 / 60.0, 10000.0 * 2 * kPi / 60.0), 0.04, 1e-12);
  EXPECT_EQ(model.feedPerTooth(20.0, 0.0), 0.0);
}

TEST(CuttingCoefficients, UnknownMaterialListsTheKnownOnes) {
  try {
    findCuttingCoefficients("unobtainium");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("Al7075-T6"), std::string::npos);
  }
}

}  // namespace
}  // namespace vmt::machining
