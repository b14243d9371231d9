// vmt-cnc: plans an NC program for a machine's axis limits and reports what the interpolator
// makes of it: filter times, cycle time, the largest velocity, acceleration, jerk per axis and the
// largest contour error of the setpoints, sampled at the CNC's interpolation period; optionally
// the setpoints as CSV.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cnc/NcProgram.h"

namespace {

struct Options {
  std::string gcode;
  std::vector<double> velocity, acceleration, jerk;  ///< 3 (X, Y, Z) or 6 (and A, B, C) values
  double tolerance_m = 1e-5;
  double feedOverride = 1;
  double toolChangeTime_s = 0;
  double period_s = 1e-3;
  std::string output;
};

/// The limits given on the command line over the defaults: X, Y, Z, and A, B, C if given.
void override(vmt::cnc::AxisVector& limits, const std::vector<double>& values) {
  for (size_t axis = 0; axis < values.size(); ++axis) limits[static_cast<Eigen::Index>(axis)] = values[axis];
}

int run(const Options& options) {
  vmt::cnc::PlannerSettings settings;
  override(settings.limits.velocity, options.velocity);
  override(settings.limits.acceleration, options.acceleration);
  override(settings.limits.jerk, options.jerk);
  settings.contourTolerance_m = options.tolerance_m;
  settings.feedOverride = options.feedOverride;
  settings.toolChangeTime_s = options.toolChangeTime_s;
  const vmt::cnc::NcProgram program = vmt::cnc::NcProgram::fromFile(options.gcode, settings, vmt::cnc::AxisVector::Zero());
  const vmt::cnc::MotionPlan& plan = program.trajectory().plan();
  std::ofstream csv;
  if (!options.output.empty()) {
    csv.open(options.output);
    if (!csv) throw std::runtime_error("cannot write " + options.output);
    csv << "\"time\"";
    for (const char* quantity : {"", "v", "a", "j"})
      for (int axis = 0; axis < vmt::cnc::kAxisCount; ++axis) csv << ",\"" << quantity << vmt::cnc::kAxisNames[axis] << '"';
    csv << ",\"spindle\",\"tool\",\"contourError\"\n";
    csv.precision(12);
  }
  vmt::cnc::AxisVector maxVelocity = vmt::cnc::AxisVector::Zero(), maxAcceleration = maxVelocity, maxJerk = maxVelocity;
  double maxContourError = 0;
  const double lookBack = plan.accelerationFilter_s + plan.jerkFilter_s;
  const long samples = std::lround(std::ceil(plan.duration_s / options.period_s));
  for (long k = 0; k <= samples; ++k) {
    const double time = k * options.period_s;
    const vmt::cnc::AxisSetpoint setpoint = program.setpoint(time);
    maxVelocity = maxVelocity.cwiseMax(setpoint.velocity.cwiseAbs());
    maxAcceleration = maxAcceleration.cwiseMax(setpoint.acceleration.cwiseAbs());
    maxJerk = maxJerk.cwiseMax(setpoint.jerk.cwiseAbs());
    const double contourError = program.contourError(setpoint.position.head<3>(), time, lookBack);
    maxContourError = std::max(maxContourError, contourError);
    if (csv.is_open()) {
      const vmt::cnc::CommandChange command = program.commandAt(time);
      csv << time;
      for (const vmt::cnc::AxisVector* vector : {&setpoint.position, &setpoint.velocity, &setpoint.acceleration, &setpoint.jerk})
        for (int axis = 0; axis < vmt::cnc::kAxisCount; ++axis) csv << ',' << (*vector)[axis];
      csv << ',' << command.spindleSpeed_rpm << ',' << command.tool << ',' << contourError << '\n';
    }
  }
  std::printf("filters T1 = %.6g s, T2 = %.6g s; %zu blocks, %zu raw phases\n", plan.accelerationFilter_s, plan.jerkFilter_s,
              program.trajectory().path().size(), plan.phases.size());
  std::printf("cycle time %.6f s\n", plan.duration_s);
  for (int axis = 0; axis < vmt::cnc::kAxisCount; ++axis) {
    const char* unit = axis < 3 ? "m" : "rad";
    std::printf("axis %c: |v| <= %.6g %s/s, |a| <= %.6g %s/s2, |j| <= %.6g %s/s3\n", vmt::cnc::kAxisNames[axis], maxVelocity[axis], unit,
                maxAcceleration[axis], unit, maxJerk[axis], unit);
  }
  std::printf("contour error <= %.6g m\n", maxContourError);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmt-cnc: look-ahead feed planning and FIR interpolation of an NC program (SI units)"};
  Options options;
  app.add_option("gcode", options.gcode, "NC program (RS-274 milling subset)")->required();
  app.add_option("--velocity", options.velocity, "velocity limits X,Y,Z[,A,B,C], m/s and rad/s (default 1 and 10)")->delimiter(',')->expected(3, 6);
  app.add_option("--acceleration", options.acceleration, "acceleration limits, m/s2 and rad/s2 (default 10 and 50)")->delimiter(',')->expected(3, 6);
  app.add_option("--jerk", options.jerk, "jerk limits, m/s3 and rad/s3 (default 100 and 1000)")->delimiter(',')->expected(3, 6);
  app.add_option("--tolerance", options.tolerance_m, "contour tolerance at corners and arcs, m")->capture_default_str();
  app.add_option("--feed-override", options.feedOverride, "factor on programmed feeds")->capture_default_str();
  app.add_option("--tool-change-time", options.toolChangeTime_s, "time of a tool change, s")->capture_default_str();
  app.add_option("--period", options.period_s, "interpolation period of the samples, s")->capture_default_str();
  app.add_option("-o,--output", options.output, "CSV of the sampled setpoints");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::cerr << "vmt-cnc: " << error.what() << '\n';
    return 1;
  }
}
