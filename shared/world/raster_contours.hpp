#pragma once
// Boundary tracing of a binary raster (internal to shared/world, used by the map_server
// loader): the exact rectilinear outlines of the set pixels, as rings with the set pixels on
// their left, so outer boundaries are counter-clockwise and boundaries of holes clockwise.
// Pixels touching only at a corner are traced as separate pieces (4-connectivity). Runs in
// time linear in the number of pixels, unlike a union of per-pixel or per-run rectangles.
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::world::detail {

// `mask` is row-major, width * height, row 0 at the top. Coordinates of the result: pixel
// (row, col) covers x in [col, col + 1] * cell and y in [height - row - 1, height - row] * cell,
// so the image's lower-left corner is the origin. Collinear vertices are dropped.
std::vector<geometry::Ring> TraceContours(const std::vector<bool>& mask, int width, int height,
                                          double cell);

}  // namespace fleetmap::world::detail
