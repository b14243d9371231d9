// NcProgram: reader -> path -> plan -> trajectory, with the reader's diagnostics kept whole.
#include "cnc/NcProgram.h"

#include <algorithm>

#include "machining/GCodeReader.h"

namespace vmt::cnc {

namespace {

FirTrajectory trajectoryOf(const machining::GCodeProgram& program, const std::string& fileName, const PlannerSettings& settings) {
  if (!program.ok()) {
    std::string text;
    for (const std::string& line : program.errors) text += (text.empty() ? "" : "\n") + line;
    throw ProgramError(text);
  }
  std::vector<PathSegment> path = pathOf(program.toolpath);
  if (path.empty()) throw ProgramError(fileName + ": error: the program moves no axis");
  try {
    MotionPlan plan = planFeed(path, settings);
    return FirTrajectory(std::move(path), std::move(plan));
  } catch (const std::invalid_argument& e) {
    throw ProgramError(fileName + ": error: " + e.what());
  }
}

}  // namespace

NcProgram NcProgram::fromFile(const std::string& path, const PlannerSettings& settings, const AxisVector& origin) {
  return NcProgram(trajectoryOf(machining::GCodeReader::readFile(path), path, settings), origin);
}

NcProgram NcProgram::fromText(const std::string& text, const std::string& fileName, const PlannerSettings& settings,
                              const AxisVector& origin) {
  return NcProgram(trajectoryOf(machining::GCodeReader::read(text, fileName), fileName, settings), origin);
}

AxisSetpoint NcProgram::setpoint(double time_s) const {
  AxisSetpoint setpoint = trajectory_.at(time_s);
  setpoint.position += origin_;
  return setpoint;
}

CommandChange NcProgram::commandAt(double time_s) const {
  const std::vector<CommandChange>& commands = trajectory_.plan().commands;
  const auto next = std::upper_bound(commands.begin(), commands.end(), time_s,
                                     [](double time, const CommandChange& change) { return time < change.time_s; });
  return next == commands.begin() ? commands.front() : *(next - 1);
}

double NcProgram::contourError(const Eigen::Vector3d& machinePoint_m, double time_s, double lookBack_s) const {
  return trajectory_.distanceToPath(machinePoint_m - origin_.head<3>(), time_s - lookBack_s, time_s);
}

}  // namespace vmt::cnc
