#pragma once
// Line segments and the elementary predicates on them (distances, ray hits, crossings).
#include <optional>

#include "shared/geometry/pose.hpp"

namespace fleetmap::geometry {

struct Segment {
  Vec2 a;
  Vec2 b;
  double Length() const { return (b - a).norm(); }
  Vec2 Midpoint() const { return 0.5 * (a + b); }
};

// Euclidean distance from p to the closest point of s.
double DistanceToSegment(const Vec2& p, const Segment& s);
// The closest point of s to p.
Vec2 ClosestPointOnSegment(const Vec2& p, const Segment& s);
// Distance t >= 0 along the unit direction `dir` from `origin` to the first point of s, if the
// ray meets s (a ray running along a collinear segment meets it at its nearer end).
std::optional<double> RayHit(const Vec2& origin, const Vec2& dir, const Segment& s);
// True when the two segments share at least one point (touching counts).
bool SegmentsIntersect(const Segment& s1, const Segment& s2);
// True when they cross at a single point interior to both (touching at ends does not count).
bool SegmentsCrossProperly(const Segment& s1, const Segment& s2);
// z of the cross product (b - a) x (c - a): > 0 when c is left of a->b.
double Orient(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace fleetmap::geometry
