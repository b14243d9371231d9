// The C API of the machining engine (runtime/machining/MachiningCApi.h): the same cut through the
// API and through CuttingProcess gives bit-identical forces; bad arguments end in
// vmt_external_error (an ExternalFunctionError here, as in a simulation) naming the function; the
// destructor writes the STL file of the machined part.
#include "machining/MachiningCApi.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "machining/CuttingProcess.h"
#include "machining/DexelMesher.h"
#include "solver/ExternalError.h"

namespace vmt::machining {
namespace {

using runtime::ExternalFunctionError;

const CuttingCoefficients& al7075() { return findCuttingCoefficients("Al7075-T6"); }

// A 30 x 20 x 10 mm block, a flat end mill D = 10 mm, 3 flutes, helix 30 deg, flutes 20 mm,
// the tip 3 mm deep at x = -8 mm.
void* createSlotProcess(const char* stlFile = "", int shape = VMT_MACHINING_FLAT, double resolution = 0.2, double diameter = 10.0) {
  const CuttingCoefficients& k = al7075();
  return vmt_machining_process_create(0, 0, 0, 30, 20, 10, resolution, shape, diameter, 3, 30, 20, 0, k.tangentialShear, k.radialShear,
                                      k.axialShear, k.tangentialEdge, k.radialEdge, k.axialEdge, -8, 10, 7, stlFile);
}

// The message of the ExternalFunctionError that `call` raises, or "" when it raises none.
template <typename Call>
std::string externalError(Call call) {
  try {
    call();
  } catch (const ExternalFunctionError& e) {
    return e.what();
  }
  return "";
}

TEST(MachiningCApi, ForcesEqualThoseOfCuttingProcess) {
  void* handle = createSlotProcess();
  const CuttingTool tool(ToolShape::Flat, 10, 3, 30, 20);
  CuttingProcess direct(DexelWorkpiece::box({0, 0, 0}, {30, 20, 10}, 0.2), tool, al7075(), EngagementSettings{},
                        ToolPose{{-8, 10, 7}, Vector3::UnitZ()});
  for (int step = 1; step <= 10; ++step) {
    const double x = -8 + 1.5 * step;
    EXPECT_EQ(vmt_machining_update(handle, x, 10, 7), step);
    direct.updateEngagement({{x, 10, 7}, Vector3::UnitZ()});
  }
  const double omega = 8000 * 2 * std::numbers::pi / 60, vx = 1000.0 / 60;
  for (double theta : {0.0, 0.3, 1.7, 4.0}) {
    const CuttingForces expected = direct.forces(theta, direct.pose(), {{vx, 0, 0}, omega});
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_EQ(vmt_machining_force(handle, VMT_MACHINING_FORCE_X + axis, theta, vx, 0, 0, omega), expected.force_W[axis]);
    EXPECT_EQ(vmt_machining_force(handle, VMT_MACHINING_TORQUE, theta, vx, 0, 0, omega), expected.torque_Nm);
    EXPECT_EQ(vmt_machining_force(handle, VMT_MACHINING_POWER, theta, vx, 0, 0, omega), expected.power_W);
  }
  EXPECT_NE(vmt_machining_force(handle, VMT_MACHINING_FORCE_Y, 0.3, vx, 0, 0, omega), 0.0);
  // Removed: the slot of the updates, 3 mm deep and 10 mm wide from x = 0 to 7, plus the half disc
  // in front (Pappus: the swept stadium's area inside the block), up to the dexel resolution.
  const double area = 10.0 * 7.0 + std::numbers::pi * 25 / 2;
  EXPECT_NEAR(vmt_machining_removed_volume(handle), 3.0 * area, 0.03 * 3.0 * area);
  vmt_machining_process_destroy(handle);
}

TEST(MachiningCApi, ForceDerivativeFollowsTheForce) {
  // The chip load c = v 2 pi / (N Omega) enters the force affinely (dF = (K h + K_e) dz, h = c sin phi),
  // so along the velocity itself dF = F(v) - F(0) and along the spindle speed dF = -(F(v) - F(0)),
  // exactly; along the rotation angle a central difference of the force at a fine step.
  void* handle = createSlotProcess();
  for (int step = 1; step <= 10; ++step) vmt_machining_update(handle, -8 + 1.5 * step, 10, 7);
  const double omega = 8000 * 2 * std::numbers::pi / 60, vx = 1000.0 / 60;
  for (double theta : {0.3, 1.7, 4.0}) {
    for (int component = VMT_MACHINING_FORCE_X; component <= VMT_MACHINING_TORQUE; ++component) {
      const double shear = vmt_machining_force(handle, component, theta, vx, 0, 0, omega) - vmt_machining_force(handle, component, theta, 0, 0, 0, omega);
      const double scale = std::max(1.0, std::fabs(shear));
      EXPECT_NEAR(vmt_machining_force_derivative(handle, component, theta, vx, 0, 0, omega, 0, vx, 0, 0, 0), shear, 1e-5 * scale)
          << "component " << component << " at " << theta;
      EXPECT_NEAR(vmt_machining_force_derivative(handle, component, theta, vx, 0, 0, omega, 0, 0, 0, 0, omega), -shear, 1e-5 * scale);
      const double h = 1e-6;
      const double byAngle = (vmt_machining_force(handle, component, theta + h, vx, 0, 0, omega) -
                              vmt_machining_force(handle, component, theta - h, vx, 0, 0, omega)) / (2 * h);
      EXPECT_NEAR(vmt_machining_force_derivative(handle, component, theta, vx, 0, 0, omega, 1, 0, 0, 0, 0), byAngle,
                  1e-3 * std::max(1.0, std::fabs(byAngle)));
    }
  }
  EXPECT_EQ(vmt_machining_force_derivative(handle, VMT_MACHINING_FORCE_X, 0.3, vx, 0, 0, omega, 0, 0, 0, 0, 0), 0.0);
  vmt_machining_process_destroy(handle);
}

TEST(MachiningCApi, BadArgumentsEndInExternalErrors) {
  EXPECT_EQ(externalError([] { vmt_machining_update(nullptr, 0, 0, 0); }),
            "vmt_machining_update: the machining process is null (was it constructed?)");
  EXPECT_EQ(externalError([] { vmt_machining_force(nullptr, 1, 0, 0, 0, 0, 0); }),
            "vmt_machining_force: the machining process is null (was it constructed?)");
  EXPECT_EQ(externalError([] { createSlotProcess("", 4); }),
            "vmt_machining_process_create: tool shape 4 is not 1 (flat), 2 (bull-nose) or 3 (ball)");
  EXPECT_NE(externalError([] { createSlotProcess("", VMT_MACHINING_FLAT, 0.0); }).find("vmt_machining_process_create: "), std::string::npos);
  EXPECT_NE(externalError([] { createSlotProcess("", VMT_MACHINING_FLAT, 0.2, -1.0); }).find("vmt_machining_process_create: "),
            std::string::npos);
  void* handle = createSlotProcess();
  EXPECT_EQ(externalError([&] { vmt_machining_force(handle, 0, 0, 0, 0, 0, 0); }),
            "vmt_machining_force: component 0 is not 1..5 (Fx, Fy, Fz, torque, power)");
  EXPECT_EQ(externalError([&] { vmt_machining_force(handle, 6, 0, 0, 0, 0, 0); }),
            "vmt_machining_force: component 6 is not 1..5 (Fx, Fy, Fz, torque, power)");
  EXPECT_EQ(externalError([&] { vmt_machining_update(handle, 0, std::numeric_limits<double>::quiet_NaN(), 0); }),
            "vmt_machining_update: the tip position is not finite");
  EXPECT_EQ(externalError([&] { vmt_machining_write_stl(handle, ""); }), "vmt_machining_write_stl: no file name");
  vmt_machining_process_destroy(handle);
  vmt_machining_process_destroy(nullptr);  // a constructor that failed leaves nothing to free
}

TEST(MachiningCApi, DestructorWritesTheStlFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vmt_machining_capi_test.stl";
  std::filesystem::remove(path);
  void* handle = createSlotProcess(path.c_str());
  vmt_machining_update(handle, 5, 10, 7);
  vmt_machining_process_destroy(handle);
  ASSERT_TRUE(std::filesystem::exists(path));
  // Binary STL: 80-byte header, a triangle count, 50 bytes per triangle.
  const auto size = std::filesystem::file_size(path);
  EXPECT_GT(size, 84u);
  EXPECT_EQ((size - 84) % 50, 0u);
  std::filesystem::remove(path);

  void* unwritable = createSlotProcess("/nonexistent-directory/part.stl");
  EXPECT_NE(externalError([&] { vmt_machining_process_destroy(unwritable); }).find("vmt_machining_process_destroy: "), std::string::npos);
}

}  // namespace
}  // namespace vmt::machining
