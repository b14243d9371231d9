// Tests of the tri-dexel container: box stock volume and interval subtraction.
#include "machining/DexelWorkpiece.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vmt::machining {
namespace {

TEST(DexelWorkpiece, BoxVolumeIsExactWhenAlignedWithTheGrid) {
  const DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {10, 20, 5}, 0.5);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(workpiece.gridVolume(axis), 1000.0, 1e-9);
}

TEST(DexelWorkpiece, SubtractSplitsTrimsAndErases) {
  DexelRay ray{{0.0, 10.0}};
  DexelWorkpiece::subtract(ray, 2.0, 3.0);  // split
  ASSERT_EQ(ray.size(), 2u);
  EXPECT_DOUBLE_EQ(ray[0].hi, 2.0);
  EXPECT_DOUBLE_EQ(ray[1].lo, 3.0);
  DexelWorkpiece::subtract(ray, 1.0, 4.0);  // trims both
  ASSERT_EQ(ray.size(), 2u);
  EXPECT_DOUBLE_EQ(ray[0].hi, 1.0);
  EXPECT_DOUBLE_EQ(ray[1].lo, 4.0);
  DexelWorkpiece::subtract(ray, -1.0, 5.0);  // erases the first, trims the second
  ASSERT_EQ(ray.size(), 1u);
  EXPECT_DOUBLE_EQ(ray[0].lo, 5.0);
  DexelWorkpiece::subtract(ray, 5.0, 10.0);
  EXPECT_TRUE(ray.empty());
}

TEST(DexelWorkpiece, ContainsMaterial) {
  const DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 1.0);
  EXPECT_TRUE(workpiece.containsMaterial({5, 5, 5}, 2));
  EXPECT_FALSE(workpiece.containsMaterial({5, 5, 11}, 2));
  EXPECT_FALSE(workpiece.containsMaterial({-3, 5, 5}, 0));
}

TEST(DexelWorkpiece, RejectsBadDomains) {
  EXPECT_THROW(DexelWorkpiece::box({0, 0, 0}, {10, 0, 10}, 1.0), std::invalid_argument);
  EXPECT_THROW(DexelWorkpiece::box({0, 0, 0}, {10, 10, 10}, 0.0), std::invalid_argument);
  EXPECT_THROW(DexelWorkpiece::box({0, 0, 0}, {1e4, 1e4, 1e4}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace vmt::machining
