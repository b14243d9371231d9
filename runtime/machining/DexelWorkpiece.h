// DexelWorkpiece: the tri-dexel model of the part being machined.
//
// Three orthogonal grids of parallel rays (dexels), one along each world axis, sample the solid.
// Each ray stores the sorted, disjoint intervals of its line that lie in material, so a ray costs
// memory proportional to the number of times it crosses the surface, and a grid has one ray per
// cell of its projection plane: memory and removal time scale with the surface, not the volume.
// Ray (i, j) of grid k runs along world axis k through the cell centre
//   (c1, c2) = (domainMin[k1] + (i + 1/2) h, domainMin[k2] + (j + 1/2) h),  k1 = k+1, k2 = k+2 (mod 3)
// where h is the resolution. The rays span a fixed domain (the stock's bounding box): material is
// only ever removed, so nothing outside it can appear.
// Three grids instead of one let every surface orientation be sampled finely by at least one grid
// (a z-grid alone sees vertical walls only at its cell spacing); volume() averages the three
// estimates. Positions are in mm, in the world (workpiece) frame W.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

namespace vmt::machining {

using Vector3 = Eigen::Vector3d;

/// Material interval [lo, hi] along a ray, in mm of the ray's world coordinate.
struct DexelInterval {
  double lo;
  double hi;
};

using DexelRay = std::vector<DexelInterval>;

/// One family of parallel rays along world axis `axis`.
struct DexelGrid {
  int axis = 0;                    ///< ray direction: world axis index 0, 1, 2
  int firstAxis = 1;               ///< (axis + 1) % 3, indexed by i
  int secondAxis = 2;              ///< (axis + 2) % 3, indexed by j
  int countFirst = 0;              ///< number of rays along firstAxis
  int countSecond = 0;             ///< number of rays along secondAxis
  double firstCentre0 = 0.0;       ///< mm, firstAxis coordinate of ray i = 0
  double secondCentre0 = 0.0;      ///< mm, secondAxis coordinate of ray j = 0
  std::vector<DexelRay> rays;      ///< index i + countFirst * j

  DexelRay& ray(int i, int j) { return rays[static_cast<std::size_t>(i) + static_cast<std::size_t>(countFirst) * j]; }
  const DexelRay& ray(int i, int j) const {
    return rays[static_cast<std::size_t>(i) + static_cast<std::size_t>(countFirst) * j];
  }
};

/// Index range [begin, end) of rays of one grid along one of its two index directions.
struct RayIndexRange {
  int begin = 0;
  int end = 0;
  bool empty() const { return begin >= end; }
};

class DexelWorkpiece {
 public:
  /// Empty workpiece (no material) whose rays span [domainMin, domainMax] at `resolution` mm.
  /// @throws std::invalid_argument if the box is empty or the resolution is not positive or would
  /// need more than 10^9 rays.
  DexelWorkpiece(const Vector3& domainMin_W, const Vector3& domainMax_W, double resolution_mm);

  /// Rectangular stock: the whole domain is material.
  static DexelWorkpiece box(const Vector3& min_W, const Vector3& max_W, double resolution_mm);

  double resolution() const { return resolution_; }
  const Vector3& domainMin() const { return domainMin_; }
  const Vector3& domainMax() const { return domainMax_; }
  const DexelGrid& grid(int axis) const { return grids_[axis]; }
  DexelGrid& grid(int axis) { return grids_[axis]; }

  /// Rays of `grid` whose centre coordinate along `indexAxis` (grid.firstAxis or grid.secondAxis)
  /// lies in [lo, hi] (mm).
  RayIndexRange raysBetween(const DexelGrid& grid, int indexAxis, double lo_mm, double hi_mm) const;

  /// Volume (mm^3) measured by one grid: resolution^2 times the total interval length.
  double gridVolume(int axis) const;
  /// Mean of the three grid volumes (mm^3).
  double volume() const { return (gridVolume(0) + gridVolume(1) + gridVolume(2)) / 3.0; }
  /// Total number of intervals over all rays (a measure of the surface, for memory reports).
  std::size_t intervalCount() const;

  /// True if the ray of grid `axis` nearest to p holds material at p's coordinate along it.
  bool containsMaterial(const Vector3& p_W, int axis) const;

  /// Reserves room for `intervals` intervals on every ray, so that cuts splitting a ray up to that
  /// many intervals never allocate (a machine model calls this once, before stepping).
  void reserveIntervalsPerRay(std::size_t intervals);

  /// Removes [lo, hi] from a ray; splits an interval if needed. Allocates only when a ray gets
  /// more intervals than its capacity.
  static void subtract(DexelRay& ray, double lo_mm, double hi_mm);

 private:
  double resolution_;
  Vector3 domainMin_;
  Vector3 domainMax_;
  std::array<DexelGrid, 3> grids_;
};

}  // namespace vmt::machining
