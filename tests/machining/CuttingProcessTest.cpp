// End to end through the coupling contract: slotting with updateEngagement and forces must give the
// closed-form average slot forces of Altintas, Manufacturing Automation (2nd ed.), eq. (2.27):
// the brackets from phi = 0 to pi are written out below.
#include "machining/CuttingProcess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vmt::machining {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CuttingProcess, SlottingAverageForcesAndDeterminism) {
  const CuttingCoefficients& k = findCuttingCoefficients("Al7075-T6");
  const CuttingTool tool(ToolShape::Flat, 10.0, 3, 30.0, 20.0);
  const double depth = 4.0;
  const ToolPose start{{-10, 20, 10 - depth}, Vector3::UnitZ()};
  CuttingProcess process(DexelWorkpiece::box({0, 0, 0}, {60, 40, 10}, 0.1), tool, k, EngagementSettings{}, start);
  for (double x = -8; x <= 30.0; x += 2.0) process.updateEngagement({{x, 20, 10 - depth}, Vector3::UnitZ()});

  // 1000 mm/min at 8000 rpm: c = 1000 / (3 * 8000) mm.
  const ToolVelocity velocity{{1000.0 / 60.0, 0, 0}, 8000.0 * 2 * kPi / 60.0};
  const double c = 1000.0 / (3 * 8000.0);
  const int samples = 3600;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double torque = 0.0;
  for (int s = 0; s < samples; ++s) {
    const CuttingForces forces = process.forces(2 * kPi * s / samples, process.pose(), velocity);
    sum += forces.force_W;
    torque += forces.torque_Nm;
  }
  const Eigen::Vector3d average = sum / samples;
  // Slot (phi 0..pi) closed forms: cos 2phi and 2phi - sin 2phi brackets give 0 and 2 pi.
  const int n = 3;
  const double fx = n * depth * c / (8 * kPi) * (-k.radialShear * 2 * kPi) + n * depth / (2 * kPi) * (-2 * k.radialEdge);
  const double fy = n * depth * c / (8 * kPi) * (k.tangentialShear * 2 * kPi) + n * depth / (2 * kPi) * (2 * k.tangentialEdge);
  const double fz = n * depth / (2 * kPi) * (2 * k.axialShear * c + k.axialEdge * kPi);
  // The slices straddling the floor and the dexel resolution of the walls cost a few percent.
  EXPECT_NEAR(average.x(), fx, 0.03 * std::abs(fy));
  EXPECT_NEAR(average.y(), fy, 0.03 * std::abs(fy));
  EXPECT_NEAR(average.z(), fz, 0.03 * std::abs(fz) + 0.03 * std::abs(fy));
  // Average torque (D/2) N a / (2 pi) [Ktc c (1 - cos phi) + Kte phi]_0^pi, in N m.
  const double expectedTorque = 5.0 * n * depth / (2 * kPi) * (2 * k.tangentialShear * c + k.tangentialEdge * kPi) * 1e-3;
  EXPECT_NEAR(torque / samples, expectedTorque, 0.03 * expectedTorque);
  // Same call, same answer.
  const CuttingForces once = process.forces(0.3, process.pose(), velocity);
  const CuttingForces again = process.forces(0.3, process.pose(), velocity);
  EXPECT_EQ(once.force_W, again.force_W);
}

}  // namespace
}  // namespace vmt::machining
