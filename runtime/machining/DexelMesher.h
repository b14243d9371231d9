// DexelMesher: a closed, consistently oriented triangle mesh of the workpiece, contoured directly
// from one dexel grid ("dexel-native" contouring), and its binary STL file.
//
// Each ray of the chosen grid stands for the column of its cell (an h x h square footprint) filled
// along the ray's intervals; the mesh is the boundary of the union of these prisms: the caps of
// every interval, and on every face shared by two neighbouring columns (or a column and the outside)
// the parts of the ray where exactly one side has material, oriented towards the empty side. Side
// faces carry a vertex at every interval end of the four columns around each vertical edge, so
// there are no T-junctions: every edge is shared by two faces (four where two columns touch only
// along an edge, which a mesh reader resolves by splitting the edge).
// Consequences: the mesh volume equals the grid's dexel volume exactly; walls and floors parallel
// to the grid are exact and sharp; inclined and curved walls become stairs of one cell. The other
// two grids of the tri-dexel model are not used for the surface.
// Heights are rounded to float before meshing so that the binary STL (float) stores the vertices
// exactly and a reader sees the same closed mesh.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "machining/DexelWorkpiece.h"

namespace vmt::machining {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;          ///< mm
  std::vector<std::array<int, 3>> triangles;      ///< counter-clockwise seen from outside
};

/// Boundary mesh of the prisms of grid `axis` (2: the z grid).
TriangleMesh meshDexelGrid(const DexelWorkpiece& workpiece, int axis = 2);

/// Writes a binary STL file.
/// @throws std::runtime_error if the file cannot be written.
void writeBinaryStl(const TriangleMesh& mesh, const std::string& path);

}  // namespace vmt::machining
