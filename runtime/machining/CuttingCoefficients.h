// CuttingCoefficients: material data of the mechanistic milling force model, as plain records.
//
// The linear edge-force model (Altintas, Manufacturing Automation, 2nd ed., ch. 2) writes the
// elemental tangential, radial and axial forces on a cutting edge of length dz removing a chip of
// thickness h as dF = (Kc h + Ke) dz: a shearing coefficient Kc (N/mm^2) and an edge (ploughing)
// coefficient Ke (N/mm) per direction. Coefficients depend on the work material, the tool material
// and coating, and the cutting conditions, so every record names its source; users can pass their
// own. Shipped sets come from the review of Chinese Journal of Mechanical Engineering 34 (2021),
// doi 10.1186/s10033-021-00536-9, Table 5 (carbide tools, dry cutting).
#pragma once

#include <span>
#include <string>

namespace vmt::machining {

struct CuttingCoefficients {
  std::string name;
  double tangentialShear = 0.0;  ///< Ktc, N/mm^2
  double radialShear = 0.0;      ///< Krc, N/mm^2
  double axialShear = 0.0;       ///< Kac, N/mm^2
  double tangentialEdge = 0.0;   ///< Kte, N/mm
  double radialEdge = 0.0;       ///< Kre, N/mm
  double axialEdge = 0.0;        ///< Kae, N/mm
  std::string source;            ///< where the numbers come from
};

/// The shipped material records.
std::span<const CuttingCoefficients> builtinCuttingCoefficients();

/// Record named `name` (case-insensitive, e.g. "Al7075-T6").
/// @throws std::invalid_argument listing the known names if there is none.
const CuttingCoefficients& findCuttingCoefficients(const std::string& name);

}  // namespace vmt::machining
