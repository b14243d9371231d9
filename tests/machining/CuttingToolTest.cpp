// Tests of the cutter profile against the geometry of a torus corner (r^2 = (R - r + ...)^2 ...).
#include "machining/CuttingTool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vmt::machining {
namespace {

TEST(CuttingTool, FlatProfileIsACylinder) {
  const CuttingTool tool(ToolShape::Flat, 10.0, 3, 30.0, 20.0);
  EXPECT_DOUBLE_EQ(tool.profileRadius(0.0), 5.0);
  EXPECT_DOUBLE_EQ(tool.profileRadius(12.0), 5.0);
  EXPECT_DOUBLE_EQ(tool.lowestHeightAtRadius(4.99), 0.0);
}

TEST(CuttingTool, BallProfileIsAHemisphere) {
  // Sphere of radius R centred at height R: rho(h)^2 = R^2 - (R - h)^2.
  const CuttingTool tool(ToolShape::Ball, 8.0, 2, 0.0, 20.0);
  EXPECT_NEAR(tool.profileRadius(1.0), std::sqrt(16.0 - 9.0), 1e-12);
  EXPECT_NEAR(tool.lowestHeightAtRadius(std::sqrt(7.0)), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(tool.profileRadius(0.0), 0.0);
}

TEST(CuttingTool, BullNoseCornerIsATorus) {
  // Torus tube radius r = 2 around the circle of radius R - r = 3 at height r.
  const CuttingTool tool(ToolShape::BullNose, 10.0, 4, 35.0, 20.0, 2.0);
  EXPECT_DOUBLE_EQ(tool.profileRadius(0.0), 3.0);
  EXPECT_NEAR(tool.profileRadius(1.0), 3.0 + std::sqrt(4.0 - 1.0), 1e-12);
  EXPECT_NEAR(tool.lowestHeightAtRadius(3.0 + std::sqrt(3.0)), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(tool.lowestHeightAtRadius(2.5), 0.0);
}

TEST(CuttingTool, RejectsBadParameters) {
  EXPECT_THROW(CuttingTool(ToolShape::Flat, -1.0, 3, 30.0, 20.0), std::invalid_argument);
  EXPECT_THROW(CuttingTool(ToolShape::Flat, 10.0, 0, 30.0, 20.0), std::invalid_argument);
  EXPECT_THROW(CuttingTool(ToolShape::BullNose, 10.0, 3, 30.0, 20.0, 6.0), std::invalid_argument);
  EXPECT_THROW(CuttingTool(ToolShape::Ball, 10.0, 3, 30.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace vmt::machining
