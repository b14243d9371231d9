// See CncCApi.h. Setpoints are cached per time: the equations ask for several axes and orders at
// the same instant.
#include "cnc/CncCApi.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "cnc/NcProgram.h"
#include "external/ExternalFunctions.h"

namespace {

struct CncProgram {
  vmt::cnc::NcProgram program;
  mutable double cachedTime_s = std::nan("");
  mutable vmt::cnc::AxisSetpoint cached;
};

[[noreturn]] void fail(const char* function, const std::string& message) {
  vmt_external_error((std::string(function) + ": " + message).c_str());
}

const CncProgram& programOf(void* handle, const char* function) {
  if (handle == nullptr) fail(function, "the CNC program is null (was it constructed?)");
  return *static_cast<const CncProgram*>(handle);
}

}  // namespace

extern "C" void* vmt_cnc_program_create(const char* file, double originX, double originY, double originZ, double originA,
                                        double originB, double originC, double velocityX, double velocityY, double velocityZ,
                                        double velocityA, double velocityB, double velocityC, double accelerationX,
                                        double accelerationY, double accelerationZ, double accelerationA, double accelerationB,
                                        double accelerationC, double jerkX, double jerkY, double jerkZ, double jerkA, double jerkB,
                                        double jerkC, double contourTolerance_m, double feedOverride, double toolChangeTime_s) {
  constexpr const char* kFunction = "vmt_cnc_program_create";
  if (file == nullptr || *file == '\0') fail(kFunction, "no G-code file given");
  using vmt::cnc::AxisVector;
  vmt::cnc::PlannerSettings settings;
  settings.limits.velocity = (AxisVector() << velocityX, velocityY, velocityZ, velocityA, velocityB, velocityC).finished();
  settings.limits.acceleration =
      (AxisVector() << accelerationX, accelerationY, accelerationZ, accelerationA, accelerationB, accelerationC).finished();
  settings.limits.jerk = (AxisVector() << jerkX, jerkY, jerkZ, jerkA, jerkB, jerkC).finished();
  const AxisVector origin = (AxisVector() << originX, originY, originZ, originA, originB, originC).finished();
  settings.contourTolerance_m = contourTolerance_m;
  settings.feedOverride = feedOverride;
  settings.toolChangeTime_s = toolChangeTime_s;
  std::string error;
  try {
    return new CncProgram{vmt::cnc::NcProgram::fromFile(file, settings, origin), std::nan(""), {}};
  } catch (const vmt::cnc::ProgramError& e) {
    error = e.what();
  }
  fail(kFunction, "the NC program cannot run:\n" + error);
}

extern "C" void vmt_cnc_program_destroy(void* handle) { delete static_cast<CncProgram*>(handle); }

extern "C" double vmt_cnc_setpoint(void* handle, int axis, int order, double time_s) {
  constexpr const char* kFunction = "vmt_cnc_setpoint";
  const CncProgram& program = programOf(handle, kFunction);
  if (axis < 1 || axis > vmt::cnc::kAxisCount) fail(kFunction, "axis " + std::to_string(axis) + " is not 1..6 (X, Y, Z, A, B, C)");
  if (!std::isfinite(time_s)) fail(kFunction, "time is not finite");
  if (time_s != program.cachedTime_s) {
    program.cached = program.program.setpoint(time_s);
    program.cachedTime_s = time_s;
  }
  const vmt::cnc::AxisSetpoint& setpoint = program.cached;
  switch (order) {
    case 0: return setpoint.position[axis - 1];
    case 1: return setpoint.velocity[axis - 1];
    case 2: return setpoint.acceleration[axis - 1];
    case 3: return setpoint.jerk[axis - 1];
    default: fail(kFunction, "order " + std::to_string(order) + " is not 0 (position) .. 3 (jerk)");
  }
}

extern "C" double vmt_cnc_spindle_speed(void* handle, double time_s) {
  return programOf(handle, "vmt_cnc_spindle_speed").program.commandAt(time_s).spindleSpeed_rpm * std::numbers::pi / 30;
}

extern "C" int vmt_cnc_tool(void* handle, double time_s) { return programOf(handle, "vmt_cnc_tool").program.commandAt(time_s).tool; }

extern "C" double vmt_cnc_contour_error(void* handle, double x_m, double y_m, double z_m, double time_s, double lookBack_s) {
  constexpr const char* kFunction = "vmt_cnc_contour_error";
  const CncProgram& program = programOf(handle, kFunction);
  if (!(lookBack_s >= 0)) fail(kFunction, "look-back time must not be negative");
  return program.program.contourError({x_m, y_m, z_m}, time_s, lookBack_s + program.program.trajectory().plan().accelerationFilter_s +
                                                                   program.program.trajectory().plan().jerkFilter_s);
}

extern "C" double vmt_cnc_duration(void* handle) { return programOf(handle, "vmt_cnc_duration").program.duration_s(); }
