// CuttingProcess: sequencing of removal, engagement and forces (see the header for the contract).
#include "machining/CuttingProcess.h"

#include <utility>

namespace vmt::machining {

CuttingProcess::CuttingProcess(DexelWorkpiece workpiece, const CuttingTool& tool,
                               const CuttingCoefficients& coefficients, const EngagementSettings& settings,
                               const ToolPose& initialPose)
    : workpiece_(std::move(workpiece)),
      settings_(settings),
      forceModel_(tool, coefficients),
      engagementCalculator_(tool, settings),
      engagement_(engagementCalculator_.makeEngagement()),
      pose_(initialPose) {
  engagementCalculator_.compute(workpiece_, pose_, engagement_.feed_W, engagement_);
}

void CuttingProcess::updateEngagement(const ToolPose& pose) {
  removeLinearMove(workpiece_, forceModel_.tool(), pose.axis_W, pose_.p_WTip, pose.p_WTip, &statistics_);
  const Vector3 motion = pose.p_WTip - pose_.p_WTip;
  pose_ = pose;
  engagementCalculator_.compute(workpiece_, pose_, motion, engagement_);
}

void CuttingProcess::updateEngagementAlongArc(const ArcMove& arc) {
  removeArcMove(workpiece_, forceModel_.tool(), pose_.axis_W, arc, &statistics_);
  pose_.p_WTip = arc.pointAt(1.0);
  engagementCalculator_.compute(workpiece_, pose_, arc.tangentAt(1.0), engagement_);
}

void CuttingProcess::changeTool(const CuttingTool& tool) {
  forceModel_ = MillingForceModel(tool, forceModel_.coefficients());
  engagementCalculator_ = EngagementCalculator(tool, settings_);
  engagement_ = engagementCalculator_.makeEngagement();
  engagementCalculator_.compute(workpiece_, pose_, engagement_.feed_W, engagement_);
}

CuttingForces CuttingProcess::forces(double toolRotationAngle_rad, const ToolPose& pose,
                                     const ToolVelocity& velocity) const {
  const Vector3 axis_W = pose.axis_W.normalized();
  const Vector3 planarVelocity = velocity.v_WTip - velocity.v_WTip.dot(axis_W) * axis_W;
  const double feedPerTooth = forceModel_.feedPerTooth(planarVelocity.norm(), velocity.spindleSpeed_radps);
  return forceModel_.evaluate(engagement_, toolRotationAngle_rad, feedPerTooth, velocity.spindleSpeed_radps);
}

}  // namespace vmt::machining
