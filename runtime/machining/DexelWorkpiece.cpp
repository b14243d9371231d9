// DexelWorkpiece: grids, interval subtraction and volume (see the header for the model).
#include "machining/DexelWorkpiece.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmt::machining {

namespace {
// Intervals shorter than this (mm) are dropped: they are round-off left by grazing cuts.
constexpr double kSliverLength_mm = 1e-9;
}  // namespace

DexelWorkpiece::DexelWorkpiece(const Vector3& domainMin_W, const Vector3& domainMax_W, double resolution_mm)
    : resolution_(resolution_mm), domainMin_(domainMin_W), domainMax_(domainMax_W) {
  if (!(resolution_mm > 0.0)) throw std::invalid_argument("dexel resolution must be > 0 mm");
  const Vector3 extent = domainMax_W - domainMin_W;
  if (!(extent.minCoeff() > 0.0)) throw std::invalid_argument("stock box must have positive size on every axis");
  std::array<double, 3> counts{};
  for (int axis = 0; axis < 3; ++axis) counts[axis] = std::ceil(extent[axis] / resolution_mm - 1e-9);
  const double totalRays = counts[0] * counts[1] + counts[1] * counts[2] + counts[2] * counts[0];
  if (totalRays > 1e9)
    throw std::invalid_argument("dexel resolution too fine for this stock: more than 10^9 rays");
  for (int axis = 0; axis < 3; ++axis) {
    DexelGrid& grid = grids_[axis];
    grid.axis = axis;
    grid.firstAxis = (axis + 1) % 3;
    grid.secondAxis = (axis + 2) % 3;
    grid.countFirst = static_cast<int>(counts[grid.firstAxis]);
    grid.countSecond = static_cast<int>(counts[grid.secondAxis]);
    grid.firstCentre0 = domainMin_W[grid.firstAxis] + 0.5 * resolution_mm;
    grid.secondCentre0 = domainMin_W[grid.secondAxis] + 0.5 * resolution_mm;
    grid.rays.assign(static_cast<std::size_t>(grid.countFirst) * grid.countSecond, DexelRay{});
  }
}

DexelWorkpiece DexelWorkpiece::box(const Vector3& min_W, const Vector3& max_W, double resolution_mm) {
  DexelWorkpiece workpiece(min_W, max_W, resolution_mm);
  for (DexelGrid& grid : workpiece.grids_) {
    for (int j = 0; j < grid.countSecond; ++j) {
      for (int i = 0; i < grid.countFirst; ++i) {
        // A ray whose centre falls beyond the box (box size not a multiple of h) stays empty.
        const double c1 = grid.firstCentre0 + i * resolution_mm;
        const double c2 = grid.secondCentre0 + j * resolution_mm;
        if (c1 <= max_W[grid.firstAxis] && c2 <= max_W[grid.secondAxis])
          grid.ray(i, j).push_back({min_W[grid.axis], max_W[grid.axis]});
      }
    }
  }
  return workpiece;
}

RayIndexRange DexelWorkpiece::raysBetween(const DexelGrid& grid, int indexAxis, double lo_mm, double hi_mm) const {
  const bool first = indexAxis == grid.firstAxis;
  const double centre0 = first ? grid.firstCentre0 : grid.secondCentre0;
  const int count = first ? grid.countFirst : grid.countSecond;
  RayIndexRange range;
  range.begin = std::max(0, static_cast<int>(std::ceil((lo_mm - centre0) / resolution_)));
  range.end = std::min(count, static_cast<int>(std::floor((hi_mm - centre0) / resolution_)) + 1);
  return range;
}

double DexelWorkpiece::gridVolume(int axis) const {
  double length = 0.0;
  for (const DexelRay& ray : grids_[axis].rays)
    for (const DexelInterval& interval : ray) length += interval.hi - interval.lo;
  return length * resolution_ * resolution_;
}

std::size_t DexelWorkpiece::intervalCount() const {
  std::size_t count = 0;
  for (const DexelGrid& grid : grids_)
    for (const DexelRay& ray : grid.rays) count += ray.size();
  return count;
}

void DexelWorkpiece::reserveIntervalsPerRay(std::size_t intervals) {
  for (DexelGrid& grid : grids_)
    for (DexelRay& ray : grid.rays) ray.reserve(intervals);
}

bool DexelWorkpiece::containsMaterial(const Vector3& p_W, int axis) const {
  const DexelGrid& grid = grids_[axis];
  const int i = static_cast<int>(std::lround((p_W[grid.firstAxis] - grid.firstCentre0) / resolution_));
  const int j = static_cast<int>(std::lround((p_W[grid.secondAxis] - grid.secondCentre0) / resolution_));
  if (i < 0 || j < 0 || i >= grid.countFirst || j >= grid.countSecond) return false;
  const double s = p_W[axis];
  for (const DexelInterval& interval : grid.ray(i, j)) {
    if (s < interval.lo) return false;
    if (s <= interval.hi) return true;
  }
  return false;
}

void DexelWorkpiece::subtract(DexelRay& ray, double lo_mm, double hi_mm) {
  if (ray.empty() || !(hi_mm > lo_mm) || hi_mm <= ray.front().lo || lo_mm >= ray.back().hi) return;
  auto first = std::lower_bound(ray.begin(), ray.end(), lo_mm,
                                [](const DexelInterval& interval, double s) { return interval.hi <= s; });
  if (first == ray.end() || first->lo >= hi_mm) return;
  if (first->lo < lo_mm && first->hi > hi_mm) {
    // The cut lies strictly inside one interval: split it in two.
    const DexelInterval upper{hi_mm, first->hi};
    first->hi = lo_mm;
    ray.insert(first + 1, upper);
    return;
  }
  auto keepUntil = first;
  if (first->lo < lo_mm) {
    first->hi = lo_mm;
    if (first->hi - first->lo > kSliverLength_mm) ++keepUntil;
  }
  auto last = first;
  while (last != ray.end() && last->hi <= hi_mm) ++last;
  if (last != ray.end() && last->lo < hi_mm) {
    last->lo = hi_mm;
    if (last->hi - last->lo <= kSliverLength_mm) ++last;
  }
  ray.erase(keepUntil, last);
}

}  // namespace vmt::machining
