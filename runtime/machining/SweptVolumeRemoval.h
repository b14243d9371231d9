// SweptVolumeRemoval: subtracts the exact volume swept by a cutter along a move from every dexel
// ray it crosses.
//
// No discrete tool positions are stamped. For each ray the interval (or intervals) of the line that
// lies inside the swept solid is computed (in closed form unless said otherwise) and subtracted:
//  * Moves perpendicular to the tool axis (planar 3-axis cutting, lines and arcs): at height h above
//    the tip the cutter's cross-section is a disc of radius rho(h), so the swept solid's section is
//    the set of points within rho(h) of the 2-D path. A ray parallel to the axis at distance delta
//    from the path is inside from the height lowestHeightAtRadius(delta) up to the flute length; a
//    ray perpendicular to the axis at height h meets a capsule (line) or two discs and an annular
//    sector (arc; the arc is cut into sub-arcs of at most 90 degrees so that each sector is convex).
//  * Moves along the axis (plunge, retract): the cutter extended by the travel.
//  * Oblique lines (ramps): the swept solid is convex (a convex cutter plus a segment), so along any
//    ray it is one interval whose ends are the extremes over the path parameter t of the cutter's
//    own chord, convex / concave functions of t. Flat end mills: the chord of a disc moving along
//    the line, in closed form (an end of the t-range or a stationary point). Ball end mills: the
//    same for the cylindrical part plus the chord of the capsule swept by the sphere. Bull-nose
//    cutters (a torus, whose chord extremes have no simple closed form): golden-section search
//    and bisection to 1e-12 of the move, exact to round-off but iterative.
//  * Helical arcs with a flat end mill: the cutter's section is the same disc at every height, so at
//    a given height the sweep is the planar sweep of the sub-arc during which that height is within
//    the flutes (exact); axial rays take the lowest and highest tip over the sub-arcs that pass
//    within R of them. Ball and bull-nose cutters on a helix are the one approximation: oblique
//    chords whose deviation from the helix is below kHelixChordTolerance_mm.
// The tool axis must be parallel to a world (grid) axis, either sign, so that every ray is either
// parallel or perpendicular to it; this covers 3-axis machines with vertical or horizontal spindles.
#pragma once

#include <cstdint>

#include "machining/CuttingTool.h"
#include "machining/DexelWorkpiece.h"
#include "machining/ToolPose.h"

namespace vmt::machining {

/// Largest distance (mm) between a helical arc and the chords that replace it (ball, bull-nose).
inline constexpr double kHelixChordTolerance_mm = 1e-3;

/// Work done by removals, for benchmarks and progress reports.
struct RemovalStatistics {
  std::uint64_t moves = 0;          ///< straight or planar-arc pieces processed
  std::uint64_t rayUpdates = 0;     ///< rays that the swept solid actually intersected
};

/// Removes the volume swept by `tool` (axis axis_W) moving its tip from startTip_W to endTip_W.
/// @throws std::invalid_argument if axis_W is not parallel to a world axis.
void removeLinearMove(DexelWorkpiece& workpiece, const CuttingTool& tool, const Vector3& axis_W,
                      const Vector3& startTip_W, const Vector3& endTip_W, RemovalStatistics* statistics = nullptr);

/// Removes the volume swept along a circular (or helical) arc.
/// @throws std::invalid_argument if the arc plane is not perpendicular to the tool axis.
void removeArcMove(DexelWorkpiece& workpiece, const CuttingTool& tool, const Vector3& axis_W, const ArcMove& arc,
                   RemovalStatistics* statistics = nullptr);

/// Index (0, 1, 2) of the world axis parallel to axis_W; sets *sign to +1 or -1.
/// @throws std::invalid_argument if there is none.
int gridAxisOfToolAxis(const Vector3& axis_W, int* sign);

}  // namespace vmt::machining
