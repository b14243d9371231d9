// FirTrajectory: closed-form integrals of the raw phases and the two moving averages.
#include "cnc/FirTrajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vmt::cnc {

FirTrajectory::FirTrajectory(std::vector<PathSegment> path, MotionPlan plan) : path_(std::move(path)), plan_(std::move(plan)) {
  for (const RawPhase& phase : plan_.phases) {
    PhaseMotion motion;
    if (phase.segment < 0) {
      motion.offset = phase.restAxes - plan_.startAxes;
    } else {
      const PathSegment& segment = path_[phase.segment];
      if (segment.kind == SegmentKind::Line) {
        motion.offset = segment.axesAt(phase.startParameter) - plan_.startAxes;
        motion.velocity = segment.axesTangentAt(0) * phase.speed;
      } else {
        // Arcs move no rotary axis (the reader refuses A, B, C words with G2/G3).
        const double perMetre = 1.0 / segment.length;
        motion.offset.head<3>() = segment.centre_m + segment.planeNormal * (segment.rise_m * phase.startParameter * perMetre);
        motion.offset.tail<3>() = segment.rotaryStart_rad;
        motion.offset -= plan_.startAxes;
        motion.velocity.head<3>() = segment.planeNormal * (segment.rise_m * phase.speed * perMetre);
        motion.radius = segment.radius_m;
        motion.phase0 = segment.sweep_rad * phase.startParameter * perMetre;
        motion.angularSpeed = segment.sweep_rad * phase.speed * perMetre;
        motion.radial1.head<3>() = segment.radial1;
        motion.radial2.head<3>() = segment.radial2;
      }
    }
    motions_.push_back(motion);
    phaseStarts_s_.push_back(phase.start_s);
  }
  // Accumulate P1 and P2 at the phase starts.
  Integrals integrals{AxisVectorL::Zero(), AxisVectorL::Zero()};
  for (size_t k = 0; k < plan_.phases.size(); ++k) {
    integrals_.push_back(integrals);
    const double duration = plan_.phases[k].duration_s;
    if (!std::isfinite(duration)) break;
    const PhaseValue end = phaseValue(k, duration);
    integrals.second += integrals.first * static_cast<long double>(duration) + end.second.cast<long double>();
    integrals.first += end.first.cast<long double>();
  }
}

FirTrajectory::PhaseValue FirTrajectory::phaseValue(size_t k, double s) const {
  const PhaseMotion& motion = motions_[k];
  const AxisVector& a = motion.offset;
  const AxisVector& b = motion.velocity;
  PhaseValue value{a + b * s, b, a * s + b * (s * s / 2), a * (s * s / 2) + b * (s * s * s / 6)};
  if (motion.radius > 0) {
    const double R = motion.radius, w = motion.angularSpeed, phi0 = motion.phase0, phi = phi0 + w * s;
    const double c0 = std::cos(phi0), s0 = std::sin(phi0), c = std::cos(phi), sn = std::sin(phi);
    value.position += R * (c * motion.radial1 + sn * motion.radial2);
    value.velocity += R * w * (-sn * motion.radial1 + c * motion.radial2);
    value.first += R * ((sn - s0) / w * motion.radial1 + (c0 - c) / w * motion.radial2);
    value.second += R * (((c0 - c) / (w * w) - s * s0 / w) * motion.radial1 + (s * c0 / w - (sn - s0) / (w * w)) * motion.radial2);
  }
  return value;
}

FirTrajectory::RawState FirTrajectory::raw(double time_s) const {
  if (time_s <= 0) return {AxisVectorL::Zero(), AxisVectorL::Zero(), AxisVector::Zero(), AxisVector::Zero()};
  const size_t k = std::upper_bound(phaseStarts_s_.begin(), phaseStarts_s_.end(), time_s) - phaseStarts_s_.begin() - 1;
  const double s = time_s - phaseStarts_s_[k];
  const PhaseValue value = phaseValue(k, s);
  const Integrals& start = integrals_[k];
  return {start.first + value.first.cast<long double>(),
          start.second + start.first * static_cast<long double>(s) + value.second.cast<long double>(), value.position,
          value.velocity};
}

AxisVector FirTrajectory::rawPosition(double time_s) const { return plan_.startAxes + raw(time_s).position; }

double FirTrajectory::distanceToPath(const Eigen::Vector3d& point, double fromTime_s, double toTime_s) const {
  const auto phaseAt = [&](double time) {
    return static_cast<size_t>(std::max<long>(0, std::upper_bound(phaseStarts_s_.begin(), phaseStarts_s_.end(), time) - phaseStarts_s_.begin() - 1));
  };
  int first = static_cast<int>(path_.size()), last = -1;
  for (size_t k = phaseAt(fromTime_s); k <= phaseAt(toTime_s); ++k) {
    // A rest phase between segments j - 1 and j is looked up as its neighbours.
    const int segment = plan_.phases[k].segment;
    const int before = segment >= 0 ? segment : (k > 0 ? plan_.phases[k - 1].segment : 0);
    first = std::min(first, std::max(before, 0));
    last = std::max(last, segment >= 0 ? segment : before + 1);
  }
  first = std::max(first - 1, 0);
  last = std::min(last + 1, static_cast<int>(path_.size()) - 1);
  double distance = std::numeric_limits<double>::infinity();
  for (int j = first; j <= last; ++j) distance = std::min(distance, distanceToSegment(path_[j], point));
  return distance;
}

AxisSetpoint FirTrajectory::at(double time_s) const {
  const double T1 = plan_.accelerationFilter_s, T2 = plan_.jerkFilter_s;
  const RawState now = raw(time_s), lag1 = raw(time_s - T1), lag2 = raw(time_s - T2), lag12 = raw(time_s - T1 - T2);
  const long double scale = 1.0L / (static_cast<long double>(T1) * T2);
  const double scaleDouble = static_cast<double>(scale);
  AxisSetpoint setpoint;
  setpoint.position = plan_.startAxes + ((now.second - lag1.second - lag2.second + lag12.second) * scale).cast<double>();
  setpoint.velocity = ((now.first - lag1.first - lag2.first + lag12.first) * scale).cast<double>();
  setpoint.acceleration = (now.position - lag1.position - lag2.position + lag12.position) * scaleDouble;
  setpoint.jerk = (now.velocity - lag1.velocity - lag2.velocity + lag12.velocity) * scaleDouble;
  return setpoint;
}

}  // namespace vmt::cnc
