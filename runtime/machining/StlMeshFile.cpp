// StlMeshFile: CGAL-based STL reading, closedness check and ray casting (see the header).
#include "machining/StlMeshFile.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <vector>

namespace vmt::machining {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh readMesh(const std::string& path) {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  if (!CGAL::IO::read_STL(path, points, triangles, CGAL::parameters::verbose(false)) || triangles.empty())
    throw std::runtime_error("cannot read STL file '" + path + "'");
  PMP::repair_polygon_soup(points, triangles);
  PMP::orient_polygon_soup(points, triangles);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  // Orienting splits edges shared by four triangles (two solids touching along an edge, as two
  // dexel columns can); stitching pairs their copies again into a closed 2-manifold.
  PMP::stitch_borders(mesh);
  return mesh;
}

StlMeshSummary summarize(const Mesh& mesh) {
  StlMeshSummary summary;
  summary.triangles = mesh.number_of_faces();
  for (Mesh::Halfedge_index halfedge : mesh.halfedges())
    if (mesh.is_border(halfedge)) ++summary.borderEdges;
  summary.closed = summary.borderEdges == 0 && summary.triangles > 0;
  if (summary.closed) summary.volume_mm3 = std::abs(PMP::volume(mesh));
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  summary.min = {box.xmin(), box.ymin(), box.zmin()};
  summary.max = {box.xmax(), box.ymax(), box.zmax()};
  return summary;
}

/// Crossings of the line through `origin` along world axis `axis` with the mesh, sorted; nullopt if
/// their count is odd (the line grazes an edge or a vertex).
std::optional<std::vector<double>> crossings(const Tree& tree, const Vector3& origin, int axis) {
  Vector3 direction = Vector3::Zero();
  direction[axis] = 1.0;
  const Kernel::Ray_3 ray(Point(origin.x(), origin.y(), origin.z()),
                          Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
  std::vector<Tree::Intersection_and_primitive_id<Kernel::Ray_3>::Type> hits;
  tree.all_intersections(ray, std::back_inserter(hits));
  std::vector<double> along;
  for (const auto& hit : hits)
    if (const Point* point = boost::get<Point>(&hit.first)) along.push_back((*point)[axis]);
  std::sort(along.begin(), along.end());
  along.erase(std::unique(along.begin(), along.end(), [](double a, double b) { return b - a < 1e-9; }), along.end());
  if (along.size() % 2 != 0) return std::nullopt;
  return along;
}

}  // namespace

StlMeshSummary inspectStlFile(const std::string& path) { return summarize(readMesh(path)); }

DexelWorkpiece stockFromStlFile(const std::string& path, double resolution_mm) {
  Mesh mesh = readMesh(path);
  const StlMeshSummary summary = summarize(mesh);
  if (!summary.closed)
    throw std::runtime_error("stock mesh '" + path + "' is not closed (" + std::to_string(summary.borderEdges) +
                             " border edges): the stock must be a closed solid");
  const Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  DexelWorkpiece workpiece(summary.min, summary.max, resolution_mm);
  for (int axis = 0; axis < 3; ++axis) {
    DexelGrid& grid = workpiece.grid(axis);
    for (int j = 0; j < grid.countSecond; ++j) {
      for (int i = 0; i < grid.countFirst; ++i) {
        Vector3 origin;
        origin[axis] = summary.min[axis] - 1.0;
        origin[grid.firstAxis] = grid.firstCentre0 + i * resolution_mm;
        origin[grid.secondAxis] = grid.secondCentre0 + j * resolution_mm;
        std::optional<std::vector<double>> along = crossings(tree, origin, axis);
        for (int nudge = 1; !along && nudge <= 3; ++nudge) {
          Vector3 moved = origin;
          moved[grid.firstAxis] += 1e-6 * nudge * resolution_mm;
          moved[grid.secondAxis] += 0.7e-6 * nudge * resolution_mm;
          along = crossings(tree, moved, axis);
        }
        if (!along) continue;
        DexelRay& ray = grid.ray(i, j);
        for (std::size_t k = 0; k + 1 < along->size(); k += 2) ray.push_back({(*along)[k], (*along)[k + 1]});
      }
    }
  }
  return workpiece;
}

}  // namespace vmt::machining
