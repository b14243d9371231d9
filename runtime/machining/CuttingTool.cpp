// CuttingTool: profile of flat / bull-nose / ball end mills (see the header for the model).
#include "machining/CuttingTool.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace vmt::machining {

CuttingTool::CuttingTool(ToolShape shape, double diameter_mm, int fluteCount, double helixAngle_deg,
                         double fluteLength_mm, double cornerRadius_mm)
    : shape_(shape),
      radius_(0.5 * diameter_mm),
      fluteCount_(fluteCount),
      helixAngle_(helixAngle_deg * std::numbers::pi / 180.0),
      fluteLength_(fluteLength_mm) {
  if (!(diameter_mm > 0.0)) throw std::invalid_argument("tool diameter must be > 0 mm");
  if (fluteCount < 1 || fluteCount > 32) throw std::invalid_argument("flute count must be in 1..32");
  if (!(helixAngle_deg >= 0.0 && helixAngle_deg < 80.0))
    throw std::invalid_argument("helix angle must be in [0, 80) degrees");
  if (!(fluteLength_mm > 0.0)) throw std::invalid_argument("flute length must be > 0 mm");
  switch (shape) {
    case ToolShape::Flat: cornerRadius_ = 0.0; break;
    case ToolShape::Ball: cornerRadius_ = radius_; break;
    case ToolShape::BullNose:
      if (!(cornerRadius_mm > 0.0 && cornerRadius_mm <= radius_))
        throw std::invalid_argument("bull-nose corner radius must be in (0, D/2] mm");
      cornerRadius_ = cornerRadius_mm;
      break;
  }
  if (fluteLength_ < cornerRadius_)
    throw std::invalid_argument("flute length must be at least the corner radius");
}

double CuttingTool::profileRadius(double height_mm) const {
  const double h = std::clamp(height_mm, 0.0, fluteLength_);
  if (h >= cornerRadius_) return radius_;
  const double fromCornerCentre = cornerRadius_ - h;
  return radius_ - cornerRadius_ +
         std::sqrt(std::max(0.0, cornerRadius_ * cornerRadius_ - fromCornerCentre * fromCornerCentre));
}

double CuttingTool::lowestHeightAtRadius(double radialDistance_mm) const {
  const double flatBottomRadius = radius_ - cornerRadius_;
  if (radialDistance_mm <= flatBottomRadius) return 0.0;
  const double intoCorner = std::min(radialDistance_mm - flatBottomRadius, cornerRadius_);
  return cornerRadius_ - std::sqrt(std::max(0.0, cornerRadius_ * cornerRadius_ - intoCorner * intoCorner));
}

std::string CuttingTool::describe() const {
  std::ostringstream out;
  const char* name = shape_ == ToolShape::Flat ? "flat" : shape_ == ToolShape::Ball ? "ball" : "bull";
  out << name << " D=" << diameter();
  if (shape_ == ToolShape::BullNose) out << " r=" << cornerRadius_;
  out << " flutes=" << fluteCount_ << " helix=" << helixAngle_ * 180.0 / std::numbers::pi
      << "deg L=" << fluteLength_;
  return out.str();
}

}  // namespace vmt::machining
