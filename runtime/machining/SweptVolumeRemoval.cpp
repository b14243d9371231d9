// SweptVolumeRemoval: ray / swept-solid intervals, closed form or convex search (see the header).
//
// Notation: the tool axis is world axis m with sign sigma; the plane perpendicular to it has world
// axes (p1, p2) = (m+1, m+2) mod 3, and 2-D vectors below are (x_p1, x_p2). A ray of the grid along
// m ("axial ray") is a point q of that plane; a ray of another grid k ("transverse ray") is a line
// base + s * dir in that plane, at a fixed height above the tip, with s the world coordinate x_k.
#include "machining/SweptVolumeRemoval.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vmt::machining {

namespace {

using Vector2 = Eigen::Vector2d;

constexpr double kUnbounded_mm = 1e30;
// Below this (mm) a move has no planar or no axial component.
constexpr double kNegligibleTravel_mm = 1e-12;

/// Interval [lo, hi] of a ray parameter s; empty when hi <= lo.
struct Chord {
  double lo = kUnbounded_mm;
  double hi = -kUnbounded_mm;
  bool empty() const { return !(hi > lo); }
};

Chord intersect(const Chord& a, const Chord& b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

/// Union of two chords known to overlap (pieces of one convex set).
Chord unite(const Chord& a, const Chord& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Vector2 perpendicular(const Vector2& u) { return {-u.y(), u.x()}; }
double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Chord of the line base + s dir (|dir| = 1) inside the ball (centre, radius): a disc in 2-D.
template <class Vector>
Chord lineBallChord(const Vector& base, const Vector& dir, const Vector& centre, double radius) {
  const Vector w = base - centre;
  const double b = w.dot(dir);
  const double discriminant = b * b - (w.squaredNorm() - radius * radius);
  if (discriminant <= 0.0) return {};
  const double root = std::sqrt(discriminant);
  return {-b - root, -b + root};
}

/// Restricts a chord to the half-plane normal . (p - point) >= 0.
Chord clipToHalfPlane(Chord chord, const Vector2& base, const Vector2& dir, const Vector2& point,
                      const Vector2& normal) {
  const double offset = normal.dot(base - point);
  const double slope = normal.dot(dir);
  if (std::abs(slope) < 1e-15) return offset >= 0.0 ? chord : Chord{};
  const double root = -offset / slope;
  if (slope > 0.0) chord.lo = std::max(chord.lo, root);
  else chord.hi = std::min(chord.hi, root);
  return chord;
}

/// Parameters s with lo <= offset + s * slope <= hi.
Chord slabChord(double offset, double slope, double lo, double hi) {
  if (std::abs(slope) < 1e-15) return offset >= lo && offset <= hi ? Chord{-kUnbounded_mm, kUnbounded_mm} : Chord{};
  const double inverse = 1.0 / slope;
  const double s1 = (lo - offset) * inverse;
  const double s2 = (hi - offset) * inverse;
  return {std::min(s1, s2), std::max(s1, s2)};
}

/// Chord of the line inside the capsule of radius `radius` around segment [a, b], whose unit
/// direction u and length are given (length 0: a disc): the two end discs and the band
/// 0 <= u.(p - a) <= length, |n.(p - a)| <= radius.
Chord lineCapsuleChord(const Vector2& base, const Vector2& dir, const Vector2& a, const Vector2& b, const Vector2& u,
                       double length, double radius) {
  Chord chord = unite(lineBallChord(base, dir, a, radius), lineBallChord(base, dir, b, radius));
  if (length <= kNegligibleTravel_mm) return chord;
  const Vector2 n = perpendicular(u);
  const Vector2 fromA = base - a;
  const Chord band = intersect(slabChord(u.dot(fromA), u.dot(dir), 0.0, length),
                               slabChord(n.dot(fromA), n.dot(dir), -radius, radius));
  return unite(chord, band);
}

/// Chord of the 3-D line base + s dir (|dir| = 1) inside the capsule of radius `radius` around
/// [a, b]: the end balls and the tube, whose squared distance from the axis is quadratic in s.
Chord lineCapsuleChord(const Vector3& base, const Vector3& dir, const Vector3& a, const Vector3& b, double radius) {
  const Chord ends = unite(lineBallChord(base, dir, a, radius), lineBallChord(base, dir, b, radius));
  const double length = (b - a).norm();
  if (length <= kNegligibleTravel_mm) return ends;
  const Vector3 u = (b - a) / length;
  const Vector3 fromA = base - a;
  const double alongDir = dir.dot(u), alongBase = fromA.dot(u);
  const double quadratic = 1.0 - alongDir * alongDir;
  const double linear = fromA.dot(dir) - alongBase * alongDir;
  const double constant = fromA.squaredNorm() - alongBase * alongBase - radius * radius;
  Chord tube;
  if (quadratic < 1e-15) {
    if (constant <= 0.0) tube = {-kUnbounded_mm, kUnbounded_mm};
  } else if (const double discriminant = linear * linear - quadratic * constant; discriminant > 0.0) {
    const double root = std::sqrt(discriminant);
    tube = {(-linear - root) / quadratic, (-linear + root) / quadratic};
  }
  return unite(ends, intersect(tube, slabChord(alongBase, alongDir, 0.0, length)));
}

/// Chord of the line base + s dir with the union over t in [t.lo, t.hi] of the discs of constant
/// `radius` centred at c0 + t v. The chord's ends middle(t) -/+ sqrt(radius^2 - offset(t)^2), with
/// middle and offset affine in t, are convex / concave: each extreme is at an end of the t-range
/// where the line meets the disc, or where offset / sqrt(radius^2 - offset^2) = slope(middle) /
/// slope(offset).
Chord movingDiscChord(const Vector2& base, const Vector2& dir, const Vector2& c0, const Vector2& v, double radius,
                      const Chord& t) {
  const Vector2 normal = perpendicular(dir);
  const double offset0 = normal.dot(c0 - base), offsetSlope = normal.dot(v);
  const double middle0 = dir.dot(c0 - base), middleSlope = dir.dot(v);
  const Chord domain = intersect(t, slabChord(offset0, offsetSlope, -radius, radius));
  if (domain.lo > domain.hi) return {};
  // Largest value over the domain of side * middle(t) + sqrt(radius^2 - offset(t)^2).
  const auto reach = [&](double side) {
    const auto value = [&](double at) {
      const double offset = offset0 + offsetSlope * at;
      return side * (middle0 + middleSlope * at) + std::sqrt(std::max(0.0, radius * radius - offset * offset));
    };
    double best = std::max(value(domain.lo), value(domain.hi));
    const double norm = std::hypot(middleSlope, offsetSlope);
    if (std::abs(offsetSlope) > 1e-15 && norm > 0.0) {
      const double stationaryOffset = radius * side * middleSlope * (offsetSlope > 0.0 ? 1.0 : -1.0) / norm;
      const double stationary = (stationaryOffset - offset0) / offsetSlope;
      if (stationary > domain.lo && stationary < domain.hi) best = std::max(best, value(stationary));
    }
    return best;
  };
  return {-reach(-1.0), reach(1.0)};
}

double distanceToSegment(const Vector2& q, const Vector2& a, const Vector2& b) {
  const Vector2 along = b - a;
  const double lengthSquared = along.squaredNorm();
  const double t = lengthSquared > 0.0 ? std::clamp((q - a).dot(along) / lengthSquared, 0.0, 1.0) : 0.0;
  return (q - a - t * along).norm();
}

/// Smallest value of a convex function on [a, b] (golden-section search to 1e-12 in the argument).
template <class Function>
double convexMinimum(const Function& f, double a, double b) {
  constexpr double kInverseGolden = 0.6180339887498949;
  double best = std::min(f(a), f(b));
  double x1 = b - kInverseGolden * (b - a);
  double x2 = a + kInverseGolden * (b - a);
  double f1 = f(x1);
  double f2 = f(x2);
  while (b - a > 1e-12) {
    if (f1 <= f2) {
      b = x2; x2 = x1; f2 = f1;
      x1 = b - kInverseGolden * (b - a); f1 = f(x1);
    } else {
      a = x1; x1 = x2; f1 = f2;
      x2 = a + kInverseGolden * (b - a); f2 = f(x2);
    }
  }
  return std::min({best, f1, f2});
}

/// Argument of the minimum of a convex function on [a, b].
template <class Function>
double convexArgMinimum(const Function& f, double a, double b) {
  constexpr double kInverseGolden = 0.6180339887498949;
  while (b - a > 1e-12) {
    const double x1 = b - kInverseGolden * (b - a);
    const double x2 = a + kInverseGolden * (b - a);
    if (f(x1) <= f(x2)) b = x2;
    else a = x1;
  }
  return 0.5 * (a + b);
}

/// Root of g between `outside` (g > 0) and `inside` (g <= 0), by bisection.
template <class Function>
double boundaryBetween(const Function& g, double outside, double inside) {
  for (int iteration = 0; iteration < 60 && std::abs(inside - outside) > 1e-13; ++iteration) {
    const double middle = 0.5 * (outside + inside);
    (g(middle) > 0.0 ? outside : inside) = middle;
  }
  return inside;
}

/// The tool axis as world axis index and sign, with its perpendicular plane axes.
struct AxisFrame {
  int axis;
  int sign;
  int first;
  int second;
  Vector2 planar(const Vector3& p) const { return {p[first], p[second]}; }
};

AxisFrame makeAxisFrame(const Vector3& axis_W) {
  AxisFrame frame{};
  frame.axis = gridAxisOfToolAxis(axis_W, &frame.sign);
  frame.first = (frame.axis + 1) % 3;
  frame.second = (frame.axis + 2) % 3;
  return frame;
}

/// World box of a sweep: planar bounds of the path widened by the tool radius, and the range
/// [axialLo, axialHi] of world coordinates along the tool axis.
struct SweepBox {
  Vector3 min;
  Vector3 max;
};

SweepBox sweepBox(const AxisFrame& frame, const Vector2& planarLo, const Vector2& planarHi, double toolRadius,
                  double axialLo, double axialHi) {
  SweepBox box;
  box.min[frame.axis] = axialLo;
  box.max[frame.axis] = axialHi;
  box.min[frame.first] = planarLo.x() - toolRadius;
  box.min[frame.second] = planarLo.y() - toolRadius;
  box.max[frame.first] = planarHi.x() + toolRadius;
  box.max[frame.second] = planarHi.y() + toolRadius;
  return box;
}

/// Calls visit(ray, centreFirst, centreSecond) for every non-empty ray of grid `axis` crossing the
/// world box [boxMin, boxMax].
template <class Visit>
void forEachRayInBox(DexelWorkpiece& workpiece, int axis, const Vector3& boxMin, const Vector3& boxMax,
                     const Visit& visit) {
  DexelGrid& grid = workpiece.grid(axis);
  const RayIndexRange firstRange = workpiece.raysBetween(grid, grid.firstAxis, boxMin[grid.firstAxis], boxMax[grid.firstAxis]);
  const RayIndexRange secondRange =
      workpiece.raysBetween(grid, grid.secondAxis, boxMin[grid.secondAxis], boxMax[grid.secondAxis]);
  const double h = workpiece.resolution();
  for (int j = secondRange.begin; j < secondRange.end; ++j) {
    const double centreSecond = grid.secondCentre0 + j * h;
    for (int i = firstRange.begin; i < firstRange.end; ++i) {
      DexelRay& ray = grid.ray(i, j);
      if (ray.empty() || ray.front().lo >= boxMax[axis] || ray.back().hi <= boxMin[axis]) continue;
      visit(ray, grid.firstCentre0 + i * h, centreSecond);
    }
  }
}

/// A transverse ray as a 2-D line in the plane (p1, p2): s is the world coordinate along the ray.
struct TransverseLine {
  Vector2 base;
  Vector2 dir;
  double heightCoordinate;  ///< world coordinate x_m of the ray
};

TransverseLine transverseLine(const AxisFrame& frame, const DexelGrid& grid, double centreFirst, double centreSecond) {
  const bool firstIsAxis = grid.firstAxis == frame.axis;
  const double other = firstIsAxis ? centreSecond : centreFirst;
  TransverseLine line;
  line.heightCoordinate = firstIsAxis ? centreFirst : centreSecond;
  if (grid.axis == frame.first) {
    line.base = {0.0, other};
    line.dir = {1.0, 0.0};
  } else {
    line.base = {other, 0.0};
    line.dir = {0.0, 1.0};
  }
  return line;
}

void subtractChord(DexelRay& ray, const Chord& chord, bool* hit) {
  if (chord.empty()) return;
  DexelWorkpiece::subtract(ray, chord.lo, chord.hi);
  *hit = true;
}

/// Straight planar path (possibly a single point: a stationary or plunging tool).
struct SegmentPath {
  SegmentPath(const Vector2& from, const Vector2& to)
      : start(from), end(to), length((to - from).norm()),
        direction(length > kNegligibleTravel_mm ? Vector2((to - from) / length) : Vector2(1, 0)) {}

  Vector2 start;
  Vector2 end;
  double length;
  Vector2 direction;
  double distance(const Vector2& q) const { return distanceToSegment(q, start, end); }
  void bounds(Vector2* lo, Vector2* hi) const {
    *lo = start.cwiseMin(end);
    *hi = start.cwiseMax(end);
  }
  void subtractTransverse(DexelRay& ray, const TransverseLine& line, double radius, bool* hit) const {
    subtractChord(ray, lineCapsuleChord(line.base, line.dir, start, end, direction, length, radius), hit);
  }
};

/// Planar arc of at most 90 degrees; the wedge from fromDirection counter-clockwise to toDirection
/// holds it.
struct ArcPath {
  Vector2 centre;
  double radius;
  Vector2 start;
  Vector2 end;
  Vector2 fromDirection;
  Vector2 toDirection;

  bool inWedge(const Vector2& q) const {
    const Vector2 w = q - centre;
    return cross(fromDirection, w) >= 0.0 && cross(w, toDirection) >= 0.0;
  }
  double distance(const Vector2& q) const {
    if (inWedge(q)) return std::abs((q - centre).norm() - radius);
    return std::min((q - start).norm(), (q - end).norm());
  }
  void bounds(Vector2* lo, Vector2* hi) const {
    *lo = start.cwiseMin(end);
    *hi = start.cwiseMax(end);
    for (const Vector2& direction : {Vector2(1, 0), Vector2(0, 1), Vector2(-1, 0), Vector2(0, -1)}) {
      const Vector2 extreme = centre + radius * direction;
      if (inWedge(extreme)) {
        *lo = lo->cwiseMin(extreme);
        *hi = hi->cwiseMax(extreme);
      }
    }
  }
  // Points within `tubeRadius` of the arc: the two end discs and the annular sector.
  void subtractTransverse(DexelRay& ray, const TransverseLine& line, double tubeRadius, bool* hit) const {
    subtractChord(ray, lineBallChord(line.base, line.dir, start, tubeRadius), hit);
    subtractChord(ray, lineBallChord(line.base, line.dir, end, tubeRadius), hit);
    const Chord outer = lineBallChord(line.base, line.dir, centre, radius + tubeRadius);
    if (outer.empty()) return;
    Chord wedge{-kUnbounded_mm, kUnbounded_mm};
    wedge = clipToHalfPlane(wedge, line.base, line.dir, centre, perpendicular(fromDirection));
    wedge = clipToHalfPlane(wedge, line.base, line.dir, centre, -perpendicular(toDirection));
    const Chord inner = radius > tubeRadius ? lineBallChord(line.base, line.dir, centre, radius - tubeRadius) : Chord{};
    if (inner.empty()) {
      subtractChord(ray, intersect(outer, wedge), hit);
    } else {
      subtractChord(ray, intersect({outer.lo, inner.lo}, wedge), hit);
      subtractChord(ray, intersect({inner.hi, outer.hi}, wedge), hit);
    }
  }
};

/// Removes the solid swept by the cutter (tip at world coordinate tipCoordinate along the axis,
/// cutting length `length`) while its axis follows the planar `path`.
template <class Path>
void removePlanarSweep(DexelWorkpiece& workpiece, const CuttingTool& tool, const AxisFrame& frame, const Path& path,
                       double tipCoordinate, double length, RemovalStatistics* statistics) {
  const double toolRadius = tool.radius();
  Vector2 planarLo, planarHi;
  path.bounds(&planarLo, &planarHi);
  const SweepBox box = sweepBox(frame, planarLo, planarHi, toolRadius, std::min(tipCoordinate, tipCoordinate + frame.sign * length),
                                std::max(tipCoordinate, tipCoordinate + frame.sign * length));
  std::uint64_t rayUpdates = 0;

  forEachRayInBox(workpiece, frame.axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
    const double distance = path.distance({centreFirst, centreSecond});
    if (distance > toolRadius) return;
    const double a = tipCoordinate + frame.sign * tool.lowestHeightAtRadius(distance);
    const double b = tipCoordinate + frame.sign * length;
    DexelWorkpiece::subtract(ray, std::min(a, b), std::max(a, b));
    ++rayUpdates;
  });
  for (int axis : {frame.first, frame.second}) {
    const DexelGrid& grid = workpiece.grid(axis);
    forEachRayInBox(workpiece, axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
      const TransverseLine line = transverseLine(frame, grid, centreFirst, centreSecond);
      const double height = frame.sign * (line.heightCoordinate - tipCoordinate);
      if (height < 0.0 || height > length) return;
      bool hit = false;
      path.subtractTransverse(ray, line, tool.profileRadius(height), &hit);
      rayUpdates += hit;
    });
  }
  if (statistics) {
    ++statistics->moves;
    statistics->rayUpdates += rayUpdates;
  }
}

/// The planar projection of `arc` between fractions u0 <= u1, in pieces of at most 90 degrees.
struct ArcPieces {
  std::array<ArcPath, 5> paths{};
  int count = 0;
};

ArcPieces arcPieces(const AxisFrame& frame, const ArcMove& arc, double u0, double u1) {
  ArcPieces pieces;
  const double radius = arc.radius();
  const double sweep = std::abs(arc.sweep_rad) * (u1 - u0);
  pieces.count = std::clamp(static_cast<int>(std::ceil(sweep / (0.5 * std::numbers::pi) - 1e-9)), 1, 5);
  const Vector2 centre = frame.planar(arc.centre_W);
  for (int piece = 0; piece < pieces.count; ++piece) {
    ArcPath& path = pieces.paths[piece];
    path.centre = centre;
    path.radius = radius;
    path.start = frame.planar(arc.pointAt(u0 + (u1 - u0) * piece / pieces.count));
    path.end = frame.planar(arc.pointAt(u0 + (u1 - u0) * (piece + 1) / pieces.count));
    const Vector2 startDirection = (path.start - centre) / radius;
    const Vector2 endDirection = (path.end - centre) / radius;
    path.fromDirection = arc.sweep_rad > 0.0 ? startDirection : endDirection;
    path.toDirection = arc.sweep_rad > 0.0 ? endDirection : startDirection;
  }
  return pieces;
}

/// Removes the solid swept by a flat end mill along a helix (an arc with axial travel). The tip
/// height is linear in the path fraction u and the cutter's section is a disc of radius R at every
/// height, so at a given height the swept section is the planar sweep of the sub-arc of fractions
/// at which that height is within the flutes; an axial ray is inside the tool for the fractions at
/// which the arc passes within R of it (up to two intervals of u), from the lowest to the highest
/// tip over each.
void removeFlatHelix(DexelWorkpiece& workpiece, const CuttingTool& tool, const AxisFrame& frame, const ArcMove& arc,
                     RemovalStatistics* statistics) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double toolRadius = tool.radius();
  const double length = tool.fluteLength();
  const double tipStart = frame.sign * arc.startTip_W[frame.axis];
  const double tipTravel = frame.sign * arc.axialTravel_mm;
  const Vector2 centre = frame.planar(arc.centre_W);
  const double arcRadius = arc.radius();
  const Vector2 startRadius = frame.planar(arc.startTip_W) - centre;
  const double startAngle = std::atan2(startRadius.y(), startRadius.x());
  const double sweep = std::abs(arc.sweep_rad);
  const double direction = arc.sweep_rad > 0.0 ? 1.0 : -1.0;

  const ArcPieces whole = arcPieces(frame, arc, 0.0, 1.0);
  Vector2 planarLo = whole.paths[0].start, planarHi = whole.paths[0].start;
  for (int piece = 0; piece < whole.count; ++piece) {
    Vector2 lo, hi;
    whole.paths[piece].bounds(&lo, &hi);
    planarLo = planarLo.cwiseMin(lo);
    planarHi = planarHi.cwiseMax(hi);
  }
  const double lowestTip = std::min(tipStart, tipStart + tipTravel), highestTop = std::max(tipStart, tipStart + tipTravel) + length;
  const SweepBox box = sweepBox(frame, planarLo, planarHi, toolRadius, std::min(frame.sign * lowestTip, frame.sign * highestTop),
                                std::max(frame.sign * lowestTip, frame.sign * highestTop));
  std::uint64_t rayUpdates = 0;

  forEachRayInBox(workpiece, frame.axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
    const Vector2 fromCentre = Vector2(centreFirst, centreSecond) - centre;
    const double distance = fromCentre.norm();
    // The arc point at angle theta is within R of the ray where cos(theta - angle of ray) >= kappa.
    double halfWidth = kTwoPi;
    double rayAngle = 0.0;
    if (distance > 1e-12) {
      const double kappa = (arcRadius * arcRadius + distance * distance - toolRadius * toolRadius) / (2.0 * arcRadius * distance);
      if (kappa > 1.0) return;
      halfWidth = kappa <= -1.0 ? kTwoPi : std::acos(kappa);
      rayAngle = direction * (std::atan2(fromCentre.y(), fromCentre.x()) - startAngle);
      rayAngle -= kTwoPi * std::floor(rayAngle / kTwoPi);
    } else if (arcRadius > toolRadius) {
      return;
    }
    bool hit = false;
    for (int turn = -1; turn <= 1; ++turn) {
      const double u0 = std::max(0.0, (rayAngle - halfWidth + kTwoPi * turn) / sweep);
      const double u1 = std::min(1.0, (rayAngle + halfWidth + kTwoPi * turn) / sweep);
      if (u0 > u1) continue;
      const double bottom = tipStart + std::min(u0 * tipTravel, u1 * tipTravel);
      const double top = tipStart + std::max(u0 * tipTravel, u1 * tipTravel) + length;
      DexelWorkpiece::subtract(ray, std::min(frame.sign * bottom, frame.sign * top),
                               std::max(frame.sign * bottom, frame.sign * top));
      hit = true;
    }
    rayUpdates += hit;
  });
  for (int axis : {frame.first, frame.second}) {
    const DexelGrid& grid = workpiece.grid(axis);
    forEachRayInBox(workpiece, axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
      const TransverseLine line = transverseLine(frame, grid, centreFirst, centreSecond);
      const double w = frame.sign * line.heightCoordinate;
      const Chord within = intersect({0.0, 1.0}, slabChord(w - tipStart, -tipTravel, 0.0, length));
      if (within.lo > within.hi) return;
      const ArcPieces pieces = arcPieces(frame, arc, within.lo, within.hi);
      bool hit = false;
      for (int piece = 0; piece < pieces.count; ++piece) pieces.paths[piece].subtractTransverse(ray, line, toolRadius, &hit);
      rayUpdates += hit;
    });
  }
  if (statistics) {
    ++statistics->moves;
    statistics->rayUpdates += rayUpdates;
  }
}

/// Chord of a transverse line with the solid swept by a bull-nose cutter over the path parameters
/// `t` at which the line is within the flutes; heightAtStart is the line's height above the tip at
/// t = 0, falling by tipTravel per unit t. The line meets the cutter's disc where the convex gap
/// |offset(t)| - rho(h(t)) is non-positive; the chord's ends are convex / concave in t (the swept
/// solid is convex), found by golden-section search and bisection.
Chord bullNoseChord(const CuttingTool& tool, const TransverseLine& line, const Vector2& c0, const Vector2& planarTravel,
                    double heightAtStart, double tipTravel, const Chord& t) {
  if (t.lo > t.hi) return {};
  const Vector2 normal = perpendicular(line.dir);
  const auto offsetAt = [&](double at) { return normal.dot(c0 + at * planarTravel - line.base); };
  const auto radiusAt = [&](double at) { return tool.profileRadius(heightAtStart - at * tipTravel); };
  const auto gap = [&](double at) { return std::abs(offsetAt(at)) - radiusAt(at); };
  const double closest = convexArgMinimum(gap, t.lo, t.hi);
  if (gap(closest) > 0.0) return {};
  const double tEnter = gap(t.lo) > 0.0 ? boundaryBetween(gap, t.lo, closest) : t.lo;
  const double tLeave = gap(t.hi) > 0.0 ? boundaryBetween(gap, t.hi, closest) : t.hi;
  const auto halfChord = [&](double at) {
    const double offset = offsetAt(at);
    const double radius = radiusAt(at);
    return std::sqrt(std::max(0.0, radius * radius - offset * offset));
  };
  const auto middle = [&](double at) { return line.dir.dot(c0 + at * planarTravel - line.base); };
  return {convexMinimum([&](double at) { return middle(at) - halfChord(at); }, tEnter, tLeave),
          -convexMinimum([&](double at) { return -middle(at) - halfChord(at); }, tEnter, tLeave)};
}

/// Removes the convex solid swept by the cutter along a line with planar and axial components.
/// Flat and ball cutters in closed form (moving discs, capsules); the bull-nose torus by convex
/// search over the path parameter.
void removeObliqueSweep(DexelWorkpiece& workpiece, const CuttingTool& tool, const AxisFrame& frame,
                        const Vector3& startTip_W, const Vector3& endTip_W, RemovalStatistics* statistics) {
  const double toolRadius = tool.radius();
  const double length = tool.fluteLength();
  const Vector2 c0 = frame.planar(startTip_W);
  const Vector2 planarTravel = frame.planar(endTip_W) - c0;
  // Axial coordinates w = sign * x_m grow from the tip towards the shank.
  const double tipStart = frame.sign * startTip_W[frame.axis];
  const double tipTravel = frame.sign * (endTip_W[frame.axis] - startTip_W[frame.axis]);
  // Path parameters t in [0, 1] at which the ray at axial coordinate w is between heights lo and hi.
  const auto heightRange = [&](double w, double lo, double hi) {
    return intersect({0.0, 1.0}, slabChord(w - tipStart, -tipTravel, lo, hi));
  };
  // Ball cutter: the sphere centres run along a segment, sweeping a capsule.
  Vector3 axialOffset = Vector3::Zero();
  axialOffset[frame.axis] = frame.sign * toolRadius;
  const Vector3 sphereStart = startTip_W + axialOffset, sphereEnd = endTip_W + axialOffset;
  const bool ball = tool.shape() == ToolShape::Ball, flat = tool.shape() == ToolShape::Flat;

  const double tipEnd = tipStart + tipTravel;
  const SweepBox box = sweepBox(frame, c0.cwiseMin(c0 + planarTravel), c0.cwiseMax(c0 + planarTravel), toolRadius,
                                std::min(frame.sign * std::min(tipStart, tipEnd), frame.sign * (std::max(tipStart, tipEnd) + length)),
                                std::max(frame.sign * std::min(tipStart, tipEnd), frame.sign * (std::max(tipStart, tipEnd) + length)));
  std::uint64_t rayUpdates = 0;

  forEachRayInBox(workpiece, frame.axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
    // Path parameters at which the ray is within the tool radius: a quadratic in t.
    const Vector2 fromStart = Vector2(centreFirst, centreSecond) - c0;
    const double a = planarTravel.squaredNorm();
    const double b = planarTravel.dot(fromStart);
    const double discriminant = b * b - a * (fromStart.squaredNorm() - toolRadius * toolRadius);
    if (discriminant < 0.0) return;
    const double t1 = std::max(0.0, (b - std::sqrt(discriminant)) / a);
    const double t2 = std::min(1.0, (b + std::sqrt(discriminant)) / a);
    if (t1 > t2) return;
    const double top = tipStart + std::max(t1 * tipTravel, t2 * tipTravel) + length;
    double bottom;
    if (flat) {
      bottom = tipStart + std::min(t1 * tipTravel, t2 * tipTravel);
    } else if (ball) {
      Vector3 base = Vector3::Zero(), dir = Vector3::Zero();
      base[frame.first] = centreFirst;
      base[frame.second] = centreSecond;
      dir[frame.axis] = 1.0;
      const Chord capsule = lineCapsuleChord(base, dir, sphereStart, sphereEnd, toolRadius);
      if (capsule.empty()) return;
      bottom = std::min(frame.sign * capsule.lo, frame.sign * capsule.hi);
    } else {
      const auto bottomAt = [&](double t) {
        return tipStart + t * tipTravel + tool.lowestHeightAtRadius((fromStart - t * planarTravel).norm());
      };
      bottom = convexMinimum(bottomAt, t1, t2);
    }
    DexelWorkpiece::subtract(ray, std::min(frame.sign * bottom, frame.sign * top),
                             std::max(frame.sign * bottom, frame.sign * top));
    ++rayUpdates;
  });
  for (int axis : {frame.first, frame.second}) {
    const DexelGrid& grid = workpiece.grid(axis);
    forEachRayInBox(workpiece, axis, box.min, box.max, [&](DexelRay& ray, double centreFirst, double centreSecond) {
      const TransverseLine line = transverseLine(frame, grid, centreFirst, centreSecond);
      const double w = frame.sign * line.heightCoordinate;
      Chord chord;
      if (flat) {
        chord = movingDiscChord(line.base, line.dir, c0, planarTravel, toolRadius, heightRange(w, 0.0, length));
      } else if (ball) {
        Vector3 base = Vector3::Zero(), dir = Vector3::Zero();
        base[grid.firstAxis] = centreFirst;
        base[grid.secondAxis] = centreSecond;
        dir[axis] = 1.0;
        chord = unite(lineCapsuleChord(base, dir, sphereStart, sphereEnd, toolRadius),
                      movingDiscChord(line.base, line.dir, c0, planarTravel, toolRadius,
                                      heightRange(w, toolRadius, length)));
      } else {
        chord = bullNoseChord(tool, line, c0, planarTravel, w - tipStart, tipTravel, heightRange(w, 0.0, length));
      }
      bool hit = false;
      subtractChord(ray, chord, &hit);
      rayUpdates += hit;
    });
  }
  if (statistics) {
    ++statistics->moves;
    statistics->rayUpdates += rayUpdates;
  }
}

}  // namespace

int gridAxisOfToolAxis(const Vector3& axis_W, int* sign) {
  const double norm = axis_W.norm();
  if (norm > 0.0) {
    const Vector3 unit = axis_W / norm;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(std::abs(unit[axis]) - 1.0) < 1e-12) {
        *sign = unit[axis] > 0.0 ? 1 : -1;
        return axis;
      }
    }
  }
  throw std::invalid_argument("tool axis must be parallel to a world axis (x, y or z, either sign)");
}

void removeLinearMove(DexelWorkpiece& workpiece, const CuttingTool& tool, const Vector3& axis_W,
                      const Vector3& startTip_W, const Vector3& endTip_W, RemovalStatistics* statistics) {
  const AxisFrame frame = makeAxisFrame(axis_W);
  const Vector2 c0 = frame.planar(startTip_W);
  const Vector2 c1 = frame.planar(endTip_W);
  const double axialTravel = frame.sign * (endTip_W[frame.axis] - startTip_W[frame.axis]);
  if ((c1 - c0).norm() <= kNegligibleTravel_mm) {
    // Plunge or retract: the cutter at the lower tip, lengthened by the travel.
    const double lowerTip = axialTravel >= 0.0 ? startTip_W[frame.axis] : endTip_W[frame.axis];
    removePlanarSweep(workpiece, tool, frame, SegmentPath{c0, c0}, lowerTip,
                      tool.fluteLength() + std::abs(axialTravel), statistics);
  } else if (std::abs(axialTravel) <= kNegligibleTravel_mm) {
    removePlanarSweep(workpiece, tool, frame, SegmentPath{c0, c1}, startTip_W[frame.axis], tool.fluteLength(),
                      statistics);
  } else {
    removeObliqueSweep(workpiece, tool, frame, startTip_W, endTip_W, statistics);
  }
}

void removeArcMove(DexelWorkpiece& workpiece, const CuttingTool& tool, const Vector3& axis_W, const ArcMove& arc,
                   RemovalStatistics* statistics) {
  const AxisFrame frame = makeAxisFrame(axis_W);
  if (arc.planeAxis != frame.axis)
    throw std::invalid_argument("arc plane must be perpendicular to the tool axis (select it with G17/G18/G19)");
  const double arcRadius = arc.radius();
  const double sweep = std::abs(arc.sweep_rad);
  if (arcRadius <= kNegligibleTravel_mm || sweep == 0.0) {
    removeLinearMove(workpiece, tool, axis_W, arc.startTip_W, arc.pointAt(1.0), statistics);
    return;
  }
  if (std::abs(arc.axialTravel_mm) > kNegligibleTravel_mm) {
    if (tool.shape() == ToolShape::Flat) return removeFlatHelix(workpiece, tool, frame, arc, statistics);
    // Other cutters on a helix: chords whose sagitta r (1 - cos(step / 2)) stays below the tolerance.
    const double tolerance = std::min(kHelixChordTolerance_mm, 0.5 * arcRadius);
    const int chords = std::max(1, static_cast<int>(std::ceil(sweep / (2.0 * std::acos(1.0 - tolerance / arcRadius)))));
    for (int chord = 0; chord < chords; ++chord)
      removeLinearMove(workpiece, tool, axis_W, arc.pointAt(double(chord) / chords), arc.pointAt(double(chord + 1) / chords),
                       statistics);
    return;
  }
  const ArcPieces pieces = arcPieces(frame, arc, 0.0, 1.0);
  for (int piece = 0; piece < pieces.count; ++piece)
    removePlanarSweep(workpiece, tool, frame, pieces.paths[piece], arc.startTip_W[frame.axis], tool.fluteLength(),
                      statistics);
}

}  // namespace vmt::machining
