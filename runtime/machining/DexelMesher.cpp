// DexelMesher: boundary of the union of dexel prisms (see the header for the construction).
#include "machining/DexelMesher.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

namespace vmt::machining {

namespace {

using Column = std::vector<DexelInterval>;

/// Grid columns with float-rounded, merged intervals; cells outside the grid are empty.
class Columns {
 public:
  explicit Columns(const DexelGrid& grid) : countFirst_(grid.countFirst), countSecond_(grid.countSecond) {
    columns_.resize(grid.rays.size());
    for (std::size_t index = 0; index < grid.rays.size(); ++index) {
      Column& column = columns_[index];
      for (const DexelInterval& interval : grid.rays[index]) {
        const double lo = static_cast<float>(interval.lo);
        const double hi = static_cast<float>(interval.hi);
        if (!(hi > lo)) continue;
        if (!column.empty() && column.back().hi >= lo) column.back().hi = hi;
        else column.push_back({lo, hi});
      }
    }
  }
  const Column& at(int i, int j) const {
    static const Column kEmpty;
    if (i < 0 || j < 0 || i >= countFirst_ || j >= countSecond_) return kEmpty;
    return columns_[static_cast<std::size_t>(i) + static_cast<std::size_t>(countFirst_) * j];
  }
  int countFirst() const { return countFirst_; }
  int countSecond() const { return countSecond_; }

 private:
  int countFirst_;
  int countSecond_;
  std::vector<Column> columns_;
};

/// Parts of the ray where `a` has material and `b` has not.
void difference(const Column& a, const Column& b, Column& out) {
  out.clear();
  std::size_t k = 0;
  for (const DexelInterval& interval : a) {
    double lo = interval.lo;
    while (k < b.size() && b[k].hi <= lo) ++k;
    std::size_t m = k;
    while (m < b.size() && b[m].lo < interval.hi) {
      if (b[m].lo > lo) out.push_back({lo, b[m].lo});
      lo = std::max(lo, b[m].hi);
      ++m;
    }
    if (lo < interval.hi) out.push_back({lo, interval.hi});
  }
}

class MeshBuilder {
 public:
  MeshBuilder(const DexelWorkpiece& workpiece, int axis)
      : grid_(workpiece.grid(axis)), columns_(grid_), axis_(axis), resolution_(workpiece.resolution()),
        originFirst_(workpiece.domainMin()[grid_.firstAxis]), originSecond_(workpiece.domainMin()[grid_.secondAxis]) {}

  TriangleMesh build() {
    for (int j = 0; j < columns_.countSecond(); ++j)
      for (int i = 0; i < columns_.countFirst(); ++i) addCaps(i, j);
    // Faces between column (i - 1, j) and (i, j) lie on corner line a = i, from b = j to j + 1;
    // faces between (i, j - 1) and (i, j) on b = j, from a = i to i + 1.
    Column aOnly, bOnly;
    for (int j = 0; j <= columns_.countSecond(); ++j) {
      for (int i = 0; i <= columns_.countFirst(); ++i) {
        if (j < columns_.countSecond()) {
          const Column& left = columns_.at(i - 1, j);
          const Column& right = columns_.at(i, j);
          difference(left, right, aOnly);
          difference(right, left, bOnly);
          // Normal (Q - P) x e_axis: P = (i, j), Q = (i, j + 1) gives + e_first (towards `right`).
          for (const DexelInterval& piece : aOnly) addSide({i, j}, {i, j + 1}, piece);
          for (const DexelInterval& piece : bOnly) addSide({i, j + 1}, {i, j}, piece);
        }
        if (i < columns_.countFirst()) {
          const Column& below = columns_.at(i, j - 1);
          const Column& above = columns_.at(i, j);
          difference(below, above, aOnly);
          difference(above, below, bOnly);
          // P = (i + 1, j), Q = (i, j): (Q - P) x e_axis = -e_first x e_axis = + e_second.
          for (const DexelInterval& piece : aOnly) addSide({i + 1, j}, {i, j}, piece);
          for (const DexelInterval& piece : bOnly) addSide({i, j}, {i + 1, j}, piece);
        }
      }
    }
    return std::move(mesh_);
  }

 private:
  struct Corner {
    int a;
    int b;
  };

  int vertex(const Corner& corner, double height) {
    const float h = static_cast<float>(height);
    std::uint32_t bits;
    std::memcpy(&bits, &h, sizeof bits);
    const std::uint64_t cornerId =
        static_cast<std::uint64_t>(corner.a) + static_cast<std::uint64_t>(columns_.countFirst() + 1) * corner.b;
    const auto [it, inserted] = vertexIds_.try_emplace((cornerId << 32) | bits, static_cast<int>(mesh_.vertices.size()));
    if (inserted) {
      Eigen::Vector3f p;
      p[axis_] = h;
      p[grid_.firstAxis] = static_cast<float>(originFirst_ + corner.a * resolution_);
      p[grid_.secondAxis] = static_cast<float>(originSecond_ + corner.b * resolution_);
      mesh_.vertices.push_back(p);
    }
    return it->second;
  }

  void addCaps(int i, int j) {
    const Corner c00{i, j}, c10{i + 1, j}, c11{i + 1, j + 1}, c01{i, j + 1};
    for (const DexelInterval& interval : columns_.at(i, j)) {
      // Counter-clockwise in (first, second) is outward (+e_axis) for the top cap.
      const int t[4] = {vertex(c00, interval.hi), vertex(c10, interval.hi), vertex(c11, interval.hi), vertex(c01, interval.hi)};
      mesh_.triangles.push_back({t[0], t[1], t[2]});
      mesh_.triangles.push_back({t[0], t[2], t[3]});
      const int b[4] = {vertex(c00, interval.lo), vertex(c10, interval.lo), vertex(c11, interval.lo), vertex(c01, interval.lo)};
      mesh_.triangles.push_back({b[0], b[2], b[1]});
      mesh_.triangles.push_back({b[0], b[3], b[2]});
    }
  }

  /// Interval ends of the four columns around `corner` strictly inside (lo, hi), with lo and hi.
  void chain(const Corner& corner, const DexelInterval& span, std::vector<double>& heights) const {
    heights.clear();
    heights.push_back(span.lo);
    for (int dj = -1; dj <= 0; ++dj)
      for (int di = -1; di <= 0; ++di)
        for (const DexelInterval& interval : columns_.at(corner.a + di, corner.b + dj))
          for (double end : {interval.lo, interval.hi})
            if (end > span.lo && end < span.hi) heights.push_back(end);
    heights.push_back(span.hi);
    std::sort(heights.begin() + 1, heights.end() - 1);
    heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  }

  /// Vertical face from corner P to corner Q over `span`, outward normal (Q - P) x e_axis, as a
  /// strip between the vertex chains of its two vertical edges.
  void addSide(const Corner& p, const Corner& q, const DexelInterval& span) {
    chain(p, span, left_);
    chain(q, span, right_);
    std::size_t l = 0, r = 0;
    while (l + 1 < left_.size() || r + 1 < right_.size()) {
      const int lv = vertex(p, left_[l]);
      const int rv = vertex(q, right_[r]);
      if (r + 1 < right_.size() && (l + 1 == left_.size() || right_[r + 1] <= left_[l + 1])) {
        mesh_.triangles.push_back({lv, rv, vertex(q, right_[r + 1])});
        ++r;
      } else {
        mesh_.triangles.push_back({lv, rv, vertex(p, left_[l + 1])});
        ++l;
      }
    }
  }

  const DexelGrid& grid_;
  Columns columns_;
  int axis_;
  double resolution_;
  double originFirst_;
  double originSecond_;
  TriangleMesh mesh_;
  std::unordered_map<std::uint64_t, int> vertexIds_;
  std::vector<double> left_;
  std::vector<double> right_;
};

}  // namespace

TriangleMesh meshDexelGrid(const DexelWorkpiece& workpiece, int axis) { return MeshBuilder(workpiece, axis).build(); }

void writeBinaryStl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot write STL file '" + path + "'");
  char header[80] = "VMT machined workpiece (dexel contour), mm";
  file.write(header, sizeof header);
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  file.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const std::array<int, 3>& triangle : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[triangle[0]];
    const Eigen::Vector3f& b = mesh.vertices[triangle[1]];
    const Eigen::Vector3f& c = mesh.vertices[triangle[2]];
    const Eigen::Vector3f normal = (b - a).cross(c - a).normalized();
    float record[12];
    for (int k = 0; k < 3; ++k) {
      record[k] = normal[k];
      record[3 + k] = a[k];
      record[6 + k] = b[k];
      record[9 + k] = c[k];
    }
    file.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attributes = 0;
    file.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
  if (!file) throw std::runtime_error("error while writing STL file '" + path + "'");
}

}  // namespace vmt::machining
