#pragma once
// The erosion of a multipolygon by a distance d, computed on a fixed grid of square tiles and
// kept from one call to the next: the safe region C_r- of paper section 4, made cheap to
// update as the map grows. Whether a point is at least d inside depends only on the polygon
// within d of it, so a tile's part of the erosion is the erosion of the polygon clipped to the
// tile grown by more than d (Sutherland and Hodgman 1974, ring by ring), cut back to the tile;
// the parts are stitched along the tile lines into one region. Clipper's offset grows faster
// than its input (bench/erosion_bench: 54 ms for one offset of a 5500-vertex KTH map, 31 ms
// tile by tile from scratch). An ErosionTiles keeps every tile's part and recomputes only the
// tiles whose grown square meets a boundary edge added or removed since its last call (7 ms
// there); the result is the one computing every tile afresh gives, vertex for vertex
// (tests/unit/geometry/tiled_erosion_test). Against geometry::Offset of the whole map the
// region differs by Clipper's rounding only: the vertices where it crosses a tile line are
// removed (each within 2 grid units of the line through its neighbours), and the two regions
// differ by under 1e-3 m2 on the test floors.
#include <cstddef>
#include <memory>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::geometry {

struct ErosionOptions {
  double tile_m = 12.0;            // side of the grid's squares, anchored at the origin
  double arc_tolerance_m = 0.005;  // round joins, as OffsetOptions
};

// The tiles' parts of the last erosion, reused by the next one. Not thread-safe.
class ErosionTiles {
 public:
  ErosionTiles();
  ~ErosionTiles();
  ErosionTiles(ErosionTiles&&) noexcept;
  ErosionTiles& operator=(ErosionTiles&&) noexcept;

  // The points of `polygons` (the conventions of polygon_ops.hpp) at least distance_m inside,
  // as Offset(polygons, -distance_m) with round joins. Throws std::invalid_argument for a
  // distance that is not finite and positive, or for bad options; the tiles kept are then
  // forgotten.
  MultiPolygon Erode(const MultiPolygon& polygons, double distance_m,
                     const ErosionOptions& options = {});
  // Tiles with a boundary edge near them in the last call, and how many of those were
  // recomputed rather than reused (for tests and benchmarks).
  std::size_t LastBoundaryTiles() const;
  std::size_t LastRecomputedTiles() const;
  // Whether the last call's parts were stitched along the tile lines (the fast way) rather
  // than merged by Clipper's union (when stitching finds a chain that does not close).
  bool LastStitched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ErosionTiles().Erode(...): the same region, with nothing kept.
MultiPolygon ErodeTiled(const MultiPolygon& polygons, double distance_m,
                        const ErosionOptions& options = {});

}  // namespace fleetmap::geometry
