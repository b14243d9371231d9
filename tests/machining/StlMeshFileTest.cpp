// STL in and out: CGAL reads back the dexel contour of a machined part as a closed mesh whose
// volume is the z-grid dexel volume (the contour is the boundary of the union of dexel prisms,
// whose volume is h^2 times the interval lengths); stock from closed meshes, refusal of open ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "machining/DexelMesher.h"
#include "machining/StlMeshFile.h"
#include "machining/SweptVolumeRemoval.h"

namespace vmt::machining {
namespace {

const std::string kData = VMT_MACHINING_TEST_DATA;

std::string temporaryPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vmt_machining_" + name)).string();
}

TEST(StlMeshFile, ClosedBoxAndOpenBox) {
  const StlMeshSummary box = inspectStlFile(kData + "/box_10x20x5.stl");
  EXPECT_TRUE(box.closed);
  EXPECT_EQ(box.triangles, 12u);
  EXPECT_NEAR(box.volume_mm3, 1000.0, 1e-9);  // 10 x 20 x 5
  const StlMeshSummary open = inspectStlFile(kData + "/open_box.stl");
  EXPECT_FALSE(open.closed);
  try {
    stockFromStlFile(kData + "/open_box.stl", 0.5);
    FAIL() << "an open mesh must be refused";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("is not closed (4 border edges)"), std::string::npos) << error.what();
  }
  EXPECT_THROW(inspectStlFile(kData + "/missing.stl"), std::runtime_error);
}

TEST(StlMeshFile, StockFromClosedMesh) {
  const DexelWorkpiece stock = stockFromStlFile(kData + "/box_10x20x5.stl", 0.5);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(stock.gridVolume(axis), 1000.0, 1e-9);
}

// Columns that touch only along an edge (diagonal neighbours, or one ending where its neighbour
// starts) give edges shared by four triangles; the mesh must still read back closed, with the
// volume of the columns (four unit-height cells of 0.5 x 0.5 mm: 1 mm^3).
TEST(StlMeshFile, ColumnsTouchingAlongEdges) {
  DexelWorkpiece workpiece({0, 0, 0}, {2, 2, 4}, 0.5);
  DexelGrid& grid = workpiece.grid(2);
  grid.ray(0, 0).push_back({0.0, 1.0});
  grid.ray(1, 1).push_back({0.0, 1.0});
  grid.ray(3, 0).push_back({0.0, 1.0});
  grid.ray(3, 1).push_back({1.0, 2.0});
  const std::string path = temporaryPath("touching.stl");
  writeBinaryStl(meshDexelGrid(workpiece), path);
  const StlMeshSummary summary = inspectStlFile(path);
  EXPECT_TRUE(summary.closed) << summary.borderEdges << " border edges";
  EXPECT_NEAR(summary.volume_mm3, 1.0, 1e-9);
  std::filesystem::remove(path);
}

TEST(StlMeshFile, MachinedPartRoundTrip) {
  DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {30, 30, 10}, 0.2);
  const CuttingTool flat(ToolShape::Flat, 6.0, 3, 30.0, 20.0);
  const CuttingTool ball(ToolShape::Ball, 4.0, 2, 30.0, 20.0);
  removeLinearMove(workpiece, flat, Vector3::UnitZ(), {-5, 8, 7}, {35, 8, 7});
  removeLinearMove(workpiece, ball, Vector3::UnitZ(), {5, -5, 8}, {20, 40, 4});
  ArcMove arc;
  arc.startTip_W = {22, 20, 6};
  arc.centre_W = {18, 20, 6};
  arc.sweep_rad = 1.5 * std::numbers::pi;
  removeArcMove(workpiece, flat, Vector3::UnitZ(), arc);

  const std::string path = temporaryPath("part.stl");
  writeBinaryStl(meshDexelGrid(workpiece), path);
  const StlMeshSummary summary = inspectStlFile(path);
  EXPECT_TRUE(summary.closed);
  EXPECT_NEAR(summary.volume_mm3, workpiece.gridVolume(2), 1e-6 * workpiece.gridVolume(2));
  // Casting the same z rays through the contour finds the same intervals.
  const DexelWorkpiece reloaded = stockFromStlFile(path, 0.2);
  EXPECT_NEAR(reloaded.gridVolume(2), workpiece.gridVolume(2), 1e-6 * workpiece.gridVolume(2));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vmt::machining
