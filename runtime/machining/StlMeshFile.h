// StlMeshFile: STL meshes in and out of the dexel world, through CGAL (the only file that includes
// it, to keep CGAL's compile time in one translation unit).
//
// Reading repairs the triangle soup (merges duplicate points, drops degenerate triangles), orients
// it, builds a halfedge mesh and stitches the edges that orienting had to split (an edge shared by
// four triangles, where two solids touch along a line, becomes two manifold edges). Stock from a mesh is accepted only if that mesh is closed: each
// ray of the three dexel grids is intersected with the mesh through an AABB tree, and the sorted
// crossings pair up into material intervals (a ray grazing an edge, which would give an odd count,
// is nudged by a millionth of a cell and cast again).
#pragma once

#include <cstddef>
#include <string>

#include "machining/DexelWorkpiece.h"

namespace vmt::machining {

struct StlMeshSummary {
  std::size_t triangles = 0;
  std::size_t borderEdges = 0;  ///< halfedges without an opposite face; 0 for a closed mesh
  bool closed = false;
  double volume_mm3 = 0.0;      ///< enclosed volume (only meaningful if closed)
  Vector3 min = Vector3::Zero();
  Vector3 max = Vector3::Zero();
};

/// Reads an ASCII or binary STL file and reports whether it is closed and its volume.
/// @throws std::runtime_error if the file cannot be read as STL.
StlMeshSummary inspectStlFile(const std::string& path);

/// Tri-dexel stock from a closed STL mesh, on a domain that is the mesh's bounding box.
/// @throws std::runtime_error if the file cannot be read or the mesh is not closed.
DexelWorkpiece stockFromStlFile(const std::string& path, double resolution_mm);

}  // namespace vmt::machining
