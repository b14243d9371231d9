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
  std::vector<double> velocity{1, 1, 1}, acceleration{10, 10, 10}, jerk{100, 100, 100};
  double tolerance_m = 1e-5;
  double feedOverride = 1;
  double toolChangeTime_s = 0;
  double period_s = 1e-3;
  std::string output;
};

Eigen::Vector3d vectorOf(const std::vector<double>& values) { return {values[0], values[1], values[2]}; }

int run(const Options& options) {
  vmt::cnc::PlannerSettings settings;
  settings.limits = {vectorOf(options.velocity), vectorOf(options.acceleration), vectorOf(options.jerk)};
  settings.contourTolerance_m = options.tolerance_m;
  settings.feedOverride = options.feedOverride;
  settings.toolChangeTime_s = options.toolChangeTime_s;
  const vmt::cnc::NcProgram program = vmt::cnc::NcProgram::fromFile(options.gcode, settings, Eigen::Vector3d::Zero());
  const vmt::cnc::MotionPlan& plan = program.trajectory().plan();
  std::ofstream csv;
  if (!options.output.empty()) {
    csv.open(options.output);
    if (!csv) throw std::runtime_error("cannot write " + options.output);
    csv << "\"time\",\"x\",\"y\",\"z\",\"vx\",\"vy\",\"vz\",\"ax\",\"ay\",\"az\",\"jx\",\"jy\",\"jz\",\"spindle\",\"tool\",\"contourError\"\n";
    csv.precision(12);
  }
  Eigen::Vector3d maxVelocity = Eigen::Vector3d::Zero(), maxAcceleration = maxVelocity, maxJerk = maxVelocity;
  double maxContourError = 0;
  const double lookBack = plan.accelerationFilter_s + plan.jerkFilter_s;
  const long samples = std::lround(std::ceil(plan.duration_s / options.period_s));
  for (long k = 0; k <= samples; ++k) {
    const double time = k * options.period_s;
    const vmt::cnc::AxisSetpoint setpoint = program.setpoint(time);
    maxVelocity = maxVelocity.cwiseMax(setpoint.velocity_mps.cwiseAbs());
    maxAcceleration = maxAcceleration.cwiseMax(setpoint.acceleration_mps2.cwiseAbs());
    maxJerk = maxJerk.cwiseMax(setpoint.jerk_mps3.cwiseAbs());
    const double contourError = program.contourError(setpoint.position_m, time, lookBack);
    maxContourError = std::max(maxContourError, contourError);
    if (csv.is_open()) {
      const vmt::cnc::CommandChange command = program.commandAt(time);
      csv << time;
      for (const Eigen::Vector3d* vector : {&setpoint.position_m, &setpoint.velocity_mps, &setpoint.acceleration_mps2, &setpoint.jerk_mps3})
        for (int axis = 0; axis < 3; ++axis) csv << ',' << (*vector)[axis];
      csv << ',' << command.spindleSpeed_rpm << ',' << command.tool << ',' << contourError << '\n';
    }
  }
  std::printf("filters T1 = %.6g s, T2 = %.6g s; %zu blocks, %zu raw phases\n", plan.accelerationFilter_s, plan.jerkFilter_s,
              program.trajectory().path().size(), plan.phases.size());
  std::printf("cycle time %.6f s\n", plan.duration_s);
  for (int axis = 0; axis < 3; ++axis)
    std::printf("axis %c: |v| <= %.6g m/s, |a| <= %.6g m/s2, |j| <= %.6g m/s3\n", "XYZ"[axis], maxVelocity[axis],
                maxAcceleration[axis], maxJerk[axis]);
  std::printf("contour error <= %.6g m\n", maxContourError);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmt-cnc: look-ahead feed planning and FIR interpolation of an NC program (SI units)"};
  Options options;
  app.add_option("gcode", options.gcode, "NC program (RS-274 milling subset)")->required();
  app.add_option("--velocity", options.velocity, "axis velocity limits X,Y,Z, m/s")->delimiter(',')->expected(3)->capture_default_str();
  app.add_option("--acceleration", options.acceleration, "axis acceleration limits, m/s2")->delimiter(',')->expected(3)->capture_default_str();
  app.add_option("--jerk", options.jerk, "axis jerk limits, m/s3")->delimiter(',')->expected(3)->capture_default_str();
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
