// CuttingProcess: the coupling contract between the cutting model and a machine simulation.
//
// A simulation of the machine (later: a Modelica ExternalObject) owns one CuttingProcess and calls
//  * updateEngagement(pose) once per user-chosen cut length, outside the solver's Newton
//    iterations: it removes the material swept by the straight motion since the previous update
//    (exactly, see SweptVolumeRemoval) and recomputes the tool-workpiece engagement at `pose`;
//  * forces(toolRotationAngle, pose, velocity) in every residual evaluation: it evaluates the
//    mechanistic force model on the engagement frozen at the last update. It is cheap (no geometry),
//    const, and only uses `velocity` (chip load, power) and the pose's axis (world orientation).
// Both are deterministic (same calls, same results) and allocate nothing in steady state: the
// engagement is allocated at construction, and dexel rays only grow when a cut splits a ray into
// more intervals than its capacity; DexelWorkpiece::reserveIntervalsPerRay before stepping makes
// that never happen for parts of that complexity (tested by counting operator new).
// The constant part (tool, coefficients, engagement settings) is fixed at construction; the mutable
// part is the workpiece, the last pose and the engagement (MuJoCo's model / data split).
#pragma once

#include "machining/CuttingCoefficients.h"
#include "machining/CuttingTool.h"
#include "machining/DexelWorkpiece.h"
#include "machining/EngagementCalculator.h"
#include "machining/MillingForceModel.h"
#include "machining/SweptVolumeRemoval.h"
#include "machining/ToolEngagement.h"
#include "machining/ToolPose.h"

namespace vmt::machining {

struct ToolVelocity {
  Vector3 v_WTip = Vector3::Zero();  ///< velocity of the tool tip relative to the workpiece, mm/s
  double spindleSpeed_radps = 0.0;   ///< spindle speed, rad/s (sign ignored: clockwise cutting)
};

class CuttingProcess {
 public:
  CuttingProcess(DexelWorkpiece workpiece, const CuttingTool& tool, const CuttingCoefficients& coefficients,
                 const EngagementSettings& settings, const ToolPose& initialPose);

  /// Removes the volume swept by the straight motion from the last pose to `pose`, then recomputes
  /// the engagement at `pose` with the motion's direction as feed direction.
  void updateEngagement(const ToolPose& pose);
  /// Same for a circular (or helical) motion from the last pose along `arc` (whose start must be
  /// the last pose); the feed direction is the arc's tangent at its end.
  void updateEngagementAlongArc(const ArcMove& arc);

  /// Puts another cutter in the spindle (M6) and recomputes the engagement at the current pose.
  /// Allocates: a tool change is not a steady-state call.
  void changeTool(const CuttingTool& tool);

  /// Cutting forces at `toolRotationAngle_rad` on the engagement of the last update.
  CuttingForces forces(double toolRotationAngle_rad, const ToolPose& pose, const ToolVelocity& velocity) const;

  const DexelWorkpiece& workpiece() const { return workpiece_; }
  const ToolEngagement& engagement() const { return engagement_; }
  const ToolPose& pose() const { return pose_; }
  const MillingForceModel& forceModel() const { return forceModel_; }
  const RemovalStatistics& removalStatistics() const { return statistics_; }

 private:
  DexelWorkpiece workpiece_;
  EngagementSettings settings_;
  MillingForceModel forceModel_;
  EngagementCalculator engagementCalculator_;
  ToolEngagement engagement_;
  ToolPose pose_;
  RemovalStatistics statistics_;
};

}  // namespace vmt::machining
