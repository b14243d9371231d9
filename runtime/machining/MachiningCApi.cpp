// See MachiningCApi.h. Each function checks its arguments, calls the engine, and turns every
// exception of the engine into vmt_external_error with the function's name in front.
#include "machining/MachiningCApi.h"

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "machining/CuttingProcess.h"
#include "machining/DexelMesher.h"
#include "external/ExternalFunctions.h"

namespace {

using vmt::machining::Vector3;

struct MachiningProcess {
  vmt::machining::CuttingProcess process;
  std::string stlFile;
  double initialVolume_mm3 = 0;
  long updates = 0;
};

[[noreturn]] void fail(const char* function, const std::string& message) {
  vmt_external_error((std::string(function) + ": " + message).c_str());
}

MachiningProcess& processOf(void* handle, const char* function) {
  if (handle == nullptr) fail(function, "the machining process is null (was it constructed?)");
  return *static_cast<MachiningProcess*>(handle);
}

void requireFinite(const char* function, std::initializer_list<double> values, const char* what) {
  for (double v : values)
    if (!std::isfinite(v)) fail(function, std::string(what) + " is not finite");
}

vmt::machining::ToolShape toolShape(int shape) {
  switch (shape) {
    case VMT_MACHINING_FLAT: return vmt::machining::ToolShape::Flat;
    case VMT_MACHINING_BULL_NOSE: return vmt::machining::ToolShape::BullNose;
    case VMT_MACHINING_BALL: return vmt::machining::ToolShape::Ball;
    default:
      throw std::invalid_argument("tool shape " + std::to_string(shape) + " is not 1 (flat), 2 (bull-nose) or 3 (ball)");
  }
}

void writeStl(const MachiningProcess& process, const std::string& path) {
  vmt::machining::writeBinaryStl(vmt::machining::meshDexelGrid(process.process.workpiece()), path);
}

}  // namespace

extern "C" void* vmt_machining_process_create(double xMin_mm, double yMin_mm, double zMin_mm, double xMax_mm, double yMax_mm,
                                              double zMax_mm, double resolution_mm, int shape, double diameter_mm, int flutes,
                                              double helixAngle_deg, double fluteLength_mm, double cornerRadius_mm, double Ktc,
                                              double Krc, double Kac, double Kte, double Kre, double Kae, double x0_mm,
                                              double y0_mm, double z0_mm, const char* stlFile) {
  constexpr const char* kFunction = "vmt_machining_process_create";
  requireFinite(kFunction, {xMin_mm, yMin_mm, zMin_mm, xMax_mm, yMax_mm, zMax_mm, resolution_mm}, "the stock box or resolution");
  requireFinite(kFunction, {Ktc, Krc, Kac, Kte, Kre, Kae}, "a cutting coefficient");
  requireFinite(kFunction, {x0_mm, y0_mm, z0_mm}, "the initial tip position");
  try {
    const vmt::machining::CuttingTool tool(toolShape(shape), diameter_mm, flutes, helixAngle_deg, fluteLength_mm, cornerRadius_mm);
    const vmt::machining::CuttingCoefficients coefficients{"from the model", Ktc, Krc, Kac, Kte, Kre, Kae, "the model's parameters"};
    vmt::machining::ToolPose pose;
    pose.p_WTip = Vector3(x0_mm, y0_mm, z0_mm);
    auto stock = vmt::machining::DexelWorkpiece::box(Vector3(xMin_mm, yMin_mm, zMin_mm), Vector3(xMax_mm, yMax_mm, zMax_mm), resolution_mm);
    const double volume = stock.volume();
    auto process = std::make_unique<MachiningProcess>(MachiningProcess{
        vmt::machining::CuttingProcess(std::move(stock), tool, coefficients, vmt::machining::EngagementSettings{}, pose),
        stlFile != nullptr ? stlFile : "", volume, 0});
    return process.release();
  } catch (const std::exception& e) {
    fail(kFunction, e.what());
  }
}

extern "C" void vmt_machining_process_destroy(void* handle) {
  std::unique_ptr<MachiningProcess> process(static_cast<MachiningProcess*>(handle));
  if (!process || process->stlFile.empty()) return;
  std::string error;
  try {
    writeStl(*process, process->stlFile);
  } catch (const std::exception& e) {
    error = e.what();
  }
  process.reset();  // freed before reporting: the destructor runs once whatever happens
  if (!error.empty()) fail("vmt_machining_process_destroy", error);
}

extern "C" double vmt_machining_update(void* handle, double x_mm, double y_mm, double z_mm) {
  constexpr const char* kFunction = "vmt_machining_update";
  MachiningProcess& process = processOf(handle, kFunction);
  requireFinite(kFunction, {x_mm, y_mm, z_mm}, "the tip position");
  vmt::machining::ToolPose pose = process.process.pose();
  pose.p_WTip = Vector3(x_mm, y_mm, z_mm);
  try {
    process.process.updateEngagement(pose);
  } catch (const std::exception& e) {
    fail(kFunction, e.what());
  }
  return static_cast<double>(++process.updates);
}

extern "C" double vmt_machining_force(void* handle, int component, double toolRotationAngle_rad, double vx_mmps, double vy_mmps,
                                      double vz_mmps, double spindleSpeed_radps) {
  constexpr const char* kFunction = "vmt_machining_force";
  const MachiningProcess& process = processOf(handle, kFunction);
  if (component < VMT_MACHINING_FORCE_X || component > VMT_MACHINING_POWER)
    fail(kFunction, "component " + std::to_string(component) + " is not 1..5 (Fx, Fy, Fz, torque, power)");
  requireFinite(kFunction, {toolRotationAngle_rad, vx_mmps, vy_mmps, vz_mmps, spindleSpeed_radps}, "the rotation angle, velocity or spindle speed");
  const vmt::machining::CuttingForces forces =
      process.process.forces(toolRotationAngle_rad, process.process.pose(), {Vector3(vx_mmps, vy_mmps, vz_mmps), spindleSpeed_radps});
  switch (component) {
    case VMT_MACHINING_TORQUE: return forces.torque_Nm;
    case VMT_MACHINING_POWER: return forces.power_W;
    default: return forces.force_W[component - VMT_MACHINING_FORCE_X];
  }
}

extern "C" double vmt_machining_force_derivative(void* handle, int component, double toolRotationAngle_rad, double vx_mmps,
                                                 double vy_mmps, double vz_mmps, double spindleSpeed_radps, double dAngle, double dvx,
                                                 double dvy, double dvz, double dSpeed) {
  const std::array<double, 5> point{toolRotationAngle_rad, vx_mmps, vy_mmps, vz_mmps, spindleSpeed_radps};
  const std::array<double, 5> direction{dAngle, dvx, dvy, dvz, dSpeed};
  requireFinite("vmt_machining_force_derivative", {dAngle, dvx, dvy, dvz, dSpeed}, "the derivatives of the arguments");
  // A step of 1e-7 of each argument's magnitude (at least 1e-7 of its unit) along the direction.
  double largest = 0;
  for (std::size_t i = 0; i < point.size(); ++i) largest = std::max(largest, std::fabs(direction[i]) / std::max(1.0, std::fabs(point[i])));
  if (largest == 0) return 0;
  const double step = 1e-7 / largest;
  const auto at = [&](double t) {
    return vmt_machining_force(handle, component, point[0] + t * direction[0], point[1] + t * direction[1], point[2] + t * direction[2],
                               point[3] + t * direction[3], point[4] + t * direction[4]);
  };
  const double centre = at(0), forward = (at(step) - centre) / step, backward = (centre - at(-step)) / step;
  // Smooth: both sides agree and their mean is second-order accurate; a jump shows in one side only.
  if (std::fabs(forward - backward) <= 1e-3 * std::max(std::fabs(forward), std::fabs(backward)) + 1e-9) return (forward + backward) / 2;
  return std::fabs(forward) < std::fabs(backward) ? forward : backward;
}

extern "C" double vmt_machining_removed_volume(void* handle) {
  const MachiningProcess& process = processOf(handle, "vmt_machining_removed_volume");
  return process.initialVolume_mm3 - process.process.workpiece().volume();
}

extern "C" void vmt_machining_write_stl(void* handle, const char* path) {
  constexpr const char* kFunction = "vmt_machining_write_stl";
  const MachiningProcess& process = processOf(handle, kFunction);
  if (path == nullptr || *path == '\0') fail(kFunction, "no file name");
  try {
    writeStl(process, path);
  } catch (const std::exception& e) {
    fail(kFunction, e.what());
  }
}
