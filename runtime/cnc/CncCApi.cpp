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

extern "C" void* vmt_cnc_program_create(const char* file, double originX_m, double originY_m, double originZ_m,
                                        double velocityX_mps, double velocityY_mps, double velocityZ_mps,
                                        double accelerationX_mps2, double accelerationY_mps2, double accelerationZ_mps2,
                                        double jerkX_mps3, double jerkY_mps3, double jerkZ_mps3, double contourTolerance_m,
                                        double feedOverride, double toolChangeTime_s) {
  constexpr const char* kFunction = "vmt_cnc_program_create";
  if (file == nullptr || *file == '\0') fail(kFunction, "no G-code file given");
  vmt::cnc::PlannerSettings settings;
  settings.limits.velocity_mps = {velocityX_mps, velocityY_mps, velocityZ_mps};
  settings.limits.acceleration_mps2 = {accelerationX_mps2, accelerationY_mps2, accelerationZ_mps2};
  settings.limits.jerk_mps3 = {jerkX_mps3, jerkY_mps3, jerkZ_mps3};
  settings.contourTolerance_m = contourTolerance_m;
  settings.feedOverride = feedOverride;
  settings.toolChangeTime_s = toolChangeTime_s;
  std::string error;
  try {
    return new CncProgram{vmt::cnc::NcProgram::fromFile(file, settings, {originX_m, originY_m, originZ_m}), std::nan(""), {}};
  } catch (const vmt::cnc::ProgramError& e) {
    error = e.what();
  }
  fail(kFunction, "the NC program cannot run:\n" + error);
}

extern "C" void vmt_cnc_program_destroy(void* handle) { delete static_cast<CncProgram*>(handle); }

extern "C" double vmt_cnc_setpoint(void* handle, int axis, int order, double time_s) {
  constexpr const char* kFunction = "vmt_cnc_setpoint";
  const CncProgram& program = programOf(handle, kFunction);
  if (axis < 1 || axis > 3) fail(kFunction, "axis " + std::to_string(axis) + " is not 1 (X), 2 (Y) or 3 (Z)");
  if (!std::isfinite(time_s)) fail(kFunction, "time is not finite");
  if (time_s != program.cachedTime_s) {
    program.cached = program.program.setpoint(time_s);
    program.cachedTime_s = time_s;
  }
  const vmt::cnc::AxisSetpoint& setpoint = program.cached;
  switch (order) {
    case 0: return setpoint.position_m[axis - 1];
    case 1: return setpoint.velocity_mps[axis - 1];
    case 2: return setpoint.acceleration_mps2[axis - 1];
    case 3: return setpoint.jerk_mps3[axis - 1];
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
