#pragma once
// Boolean operations and offsets on plain-double multipolygons, computed with Clipper 6.4.2
// (Angus Johnson's Vatti-based clipper) on an integer grid of kClipperUnitM metres. Clipper is
// used only inside this library's .cpp files (through clipper_detail.hpp). ARCHITECTURE.md
// ("CGAL 5.5 ... what was measured here") chose Clipper for erosion: it always returns valid
// output, even from non-simple input.
//
// Inputs: any set of rings; outer rings may be given in either orientation (they are turned
// counter-clockwise) and holes are turned clockwise; overlapping polygons are allowed (the
// fill rule is non-zero). Outputs: polygons whose outer rings are counter-clockwise and whose
// holes are clockwise, every ring strictly simple (a ring that would touch itself at a vertex
// is split there; different rings may still touch at a vertex), no ring repeating its first
// vertex. Coordinates are rounded to the grid.
#include "shared/geometry/polygon.hpp"

namespace fleetmap::geometry {

// Size of one Clipper grid unit: 10 micrometres; coordinates up to about +-10 km stay in
// Clipper's fast 62-bit range.
inline constexpr double kClipperUnitM = 1e-5;

// Options of Offset.
struct OffsetOptions {
  // Largest distance between a true arc and its polygonal approximation at round joins.
  double arc_tolerance_m = 0.005;
};

// The union of all polygons (also merges overlaps inside one argument).
MultiPolygon Union(const MultiPolygon& polygons);
MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b);
// Points of `a` that are not in `b`.
MultiPolygon Difference(const MultiPolygon& a, const MultiPolygon& b);
// Points in both `a` and `b`.
MultiPolygon Intersection(const MultiPolygon& a, const MultiPolygon& b);

// Minkowski offset with round joins of the union of `polygons`: delta_m < 0 erodes (the set
// of points at least -delta_m inside), delta_m > 0 dilates. Erosion by the robot radius gives
// the paper's SafeRegion (section 4); erode then dilate is a morphological opening. Throws
// std::invalid_argument for a non-finite delta or a non-positive arc tolerance.
MultiPolygon Offset(const MultiPolygon& polygons, double delta_m,
                    const OffsetOptions& options = {});

// The points whose winding number over `rings`, taken with their own orientation, is
// positive: counter-clockwise rings add area and clockwise rings cut it away. Assembles traced
// contours (outer boundaries counter-clockwise, boundaries of holes clockwise) into polygons
// with holes, whatever their order.
MultiPolygon FromOrientedRings(const std::vector<Ring>& rings);

// Douglas-Peucker simplification of every ring with `tolerance_m`, keeping a ring unchanged
// where its simplified version would not be simple or would vanish, followed by a union so the
// result is valid again. Used to straighten the staircase outlines of occupancy grids.
MultiPolygon SimplifyPolygons(const MultiPolygon& polygons, double tolerance_m);
// The same simplification ring by ring, without the union: rings of different polygons may
// then overlap or cross where the simplification moved them (up to tolerance_m).
MultiPolygon SimplifyRings(const MultiPolygon& polygons, double tolerance_m);

}  // namespace fleetmap::geometry
