#pragma once
// Private to the geometry library (included only by its .cpp files, never by a public
// header): the conversions between plain-double rings and Clipper 6.4.2's integer paths, and
// the boolean operation that returns valid polygons, shared by polygon_ops.cpp and
// tiled_erosion.cpp. Conventions as in polygon_ops.hpp.
#include <polyclipping/clipper.hpp>

#include "shared/geometry/polygon.hpp"
#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::geometry::clipper_detail {

namespace cl = ClipperLib;

// Positive winding: with outers turned counter-clockwise and holes clockwise, a point is in
// the set when more outers than holes surround it; a hole poking out of its outer stays empty.
inline constexpr cl::PolyFillType kFill = cl::pftPositive;

// A coordinate in grid units; throws std::invalid_argument when not finite or out of range.
cl::cInt ToGrid(double v);
// The ring on the grid, without repeated vertices.
cl::Path ToPath(const Ring& ring);
// Appends the ring unless it has no area; oriented counter-clockwise when `ccw`, clockwise
// when not, or kept as given when `keep`.
void AppendRing(const Ring& ring, bool ccw, cl::Paths& out, bool keep = false);
// Every ring, outers counter-clockwise and holes clockwise.
cl::Paths ToPaths(const MultiPolygon& polygons);
// The path in metres, turned counter-clockwise when `ccw`, clockwise when not.
Ring ToRing(const cl::Path& path, bool ccw);
// Polygons with strictly simple rings from a Clipper tree.
MultiPolygon FromPolyTree(const cl::PolyTree& tree);
// Polygons with strictly simple rings from rings that cross neither themselves nor each other
// (outers counter-clockwise, holes clockwise, in any order; a ring may touch itself at a
// vertex): each hole goes to the smallest outer around it.
MultiPolygon FromRings(const cl::Paths& rings);
// subject `type` clip with the positive fill rule, as valid polygons; throws
// std::invalid_argument when Clipper fails.
MultiPolygon Execute(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip);

}  // namespace fleetmap::geometry::clipper_detail
