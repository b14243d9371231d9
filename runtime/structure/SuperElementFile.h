// The super-element file (text, so that a body can be read and diffed by hand):
//   VMT super-element 1
//   nodes NB                          then NB lines "name x y z" (m, the body's frame)
//   modes NM                          then NM lines: the fixed-interface frequencies [Hz]
//   boundary_stiffness 6NB 6NB        then 6NB rows of Kbb~ [N/m, N, N m/rad]
//   boundary_mass 6NB 6NB             then 6NB rows of Mbb~ [kg, kg m, kg m^2]
//   coupling_mass 6NB NM              then 6NB rows of Mbm (modal coordinates mass-normalized)
// Values are written with 17 significant digits, so a file read back is the element exactly.
#pragma once

#include <string>

#include "structure/CraigBampton.h"

namespace vmt::structure {

void writeSuperElement(const std::string& path, const SuperElement& element);
// Throws FeInputError with file:line for a missing, truncated or inconsistent file.
SuperElement readSuperElement(const std::string& path);

}  // namespace vmt::structure
