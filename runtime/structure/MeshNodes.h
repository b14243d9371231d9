// The nodes of a CalculiX / Abaqus input deck (.inp, as gmsh writes it): their coordinates from
// *NODE and the node sets of *NSET (plain lists, and GENERATE ranges), following *INCLUDE.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace vmt::structure {

struct MeshNodes {
  std::map<long, std::array<double, 3>> positions;
  std::map<std::string, std::vector<long>> sets;  // names upper case, as CalculiX compares them
};

// Throws FeInputError (FeModel.h) with file:line for what cannot be read.
MeshNodes readMeshNodes(const std::string& path);

}  // namespace vmt::structure
