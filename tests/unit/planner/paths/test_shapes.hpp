#pragma once
// Small regions shared by the path tests.
#include "shared/geometry/polygon.hpp"
#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::planner::testing {

inline geometry::Ring Rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline geometry::MultiPolygon RectRegion(double x0, double y0, double x1, double y1) {
  return {geometry::Polygon{Rect(x0, y0, x1, y1), {}}};
}

// A 10 m x 6 m room split by a wall from the left side to x = 8 (y in [2.8, 3.2]): a U-shaped
// corridor whose two arms meet only past the wall's end.
inline geometry::MultiPolygon UCorridor() {
  return geometry::Difference(RectRegion(0, 0, 10, 6), RectRegion(-1, 2.8, 8, 3.2));
}

// A 10 m square with a 2 m square hole in the middle.
inline geometry::MultiPolygon SquareWithHole() {
  return geometry::Difference(RectRegion(0, 0, 10, 10), RectRegion(4, 4, 6, 6));
}

}  // namespace fleetmap::planner::testing
