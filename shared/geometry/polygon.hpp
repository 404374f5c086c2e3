#pragma once
// Plain-double polygons: a Ring is a closed loop of vertices (last vertex not repeated), a
// Polygon an outer ring with holes. Outer rings are counter-clockwise, holes clockwise.
// Exact boolean operations live in polygon_ops (Clipper/CGAL, inside .cpp files only).
#include <vector>

#include "shared/geometry/pose.hpp"
#include "shared/geometry/segment.hpp"

namespace fleetmap::geometry {

using Ring = std::vector<Vec2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

using MultiPolygon = std::vector<Polygon>;

struct Box2 {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  double Width() const { return max.x() - min.x(); }
  double Height() const { return max.y() - min.y(); }
  bool Contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  void Expand(const Vec2& p);
  void Expand(const Box2& other);
  static Box2 Empty();
  bool IsEmpty() const { return max.x() < min.x() || max.y() < min.y(); }
  // True when the two closed boxes share a point.
  bool Meets(const Box2& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y();
  }
};

// Shoelace area: positive for counter-clockwise rings.
double SignedArea(const Ring& ring);
// Area of the outer ring minus the holes.
double Area(const Polygon& polygon);
double Area(const MultiPolygon& polygons);
double Perimeter(const Ring& ring);
bool IsCounterClockwise(const Ring& ring);
// No two non-adjacent edges touch, no adjacent edges overlap, at least 3 vertices and a
// non-zero area. O(n log n) on average (grid of edges); exact enough for double inputs.
bool IsSimple(const Ring& ring);
// Even-odd point-in-ring test; points on the boundary count as inside.
bool Contains(const Ring& ring, const Vec2& p);
// Inside the outer ring and in no hole.
bool Contains(const Polygon& polygon, const Vec2& p);
bool Contains(const MultiPolygon& polygons, const Vec2& p);
// Edge i joins vertex i to vertex (i + 1) % n.
Segment Edge(const Ring& ring, std::size_t i);
Box2 BoundingBox(const Ring& ring);
Box2 BoundingBox(const MultiPolygon& polygons);
// The segment's box, grown by `slack` on every side.
Box2 BoundingBox(const Segment& s, double slack = 0.0);
Ring Transform(const Ring& ring, const Pose2& pose);
// Drops consecutive duplicates (closer than eps) and vertices collinear within eps.
Ring RemoveDegenerateVertices(const Ring& ring, double eps);
// Douglas-Peucker simplification of a closed ring with tolerance `tolerance` metres.
Ring SimplifyRing(const Ring& ring, double tolerance);

}  // namespace fleetmap::geometry
