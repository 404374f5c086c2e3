#include "shared/geometry/segment.hpp"

#include <algorithm>
#include <cmath>

namespace fleetmap::geometry {

double Orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

Vec2 ClosestPointOnSegment(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

double DistanceToSegment(const Vec2& p, const Segment& s) {
  return (p - ClosestPointOnSegment(p, s)).norm();
}

std::optional<double> RayHit(const Vec2& origin, const Vec2& dir, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double denom = dir.x() * e.y() - dir.y() * e.x();
  const Vec2 w = s.a - origin;
  if (std::abs(denom) < 1e-15) {
    // Parallel: a hit only when collinear, at the nearer end ahead of the origin.
    if (std::abs(w.x() * dir.y() - w.y() * dir.x()) > 1e-12) return std::nullopt;
    const double ta = w.dot(dir), tb = (s.b - origin).dot(dir);
    if (ta < 0 && tb < 0) return std::nullopt;
    if (ta <= 0 || tb <= 0) return 0.0;
    return std::min(ta, tb);
  }
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

namespace {
bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
int Sign(double v) { return (v > 0) - (v < 0); }
}  // namespace

bool SegmentsIntersect(const Segment& s1, const Segment& s2) {
  const int o1 = Sign(Orient(s1.a, s1.b, s2.a)), o2 = Sign(Orient(s1.a, s1.b, s2.b));
  const int o3 = Sign(Orient(s2.a, s2.b, s1.a)), o4 = Sign(Orient(s2.a, s2.b, s1.b));
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegment(s1.a, s1.b, s2.a)) return true;
  if (o2 == 0 && OnSegment(s1.a, s1.b, s2.b)) return true;
  if (o3 == 0 && OnSegment(s2.a, s2.b, s1.a)) return true;
  if (o4 == 0 && OnSegment(s2.a, s2.b, s1.b)) return true;
  return false;
}

bool SegmentsCrossProperly(const Segment& s1, const Segment& s2) {
  const int o1 = Sign(Orient(s1.a, s1.b, s2.a)), o2 = Sign(Orient(s1.a, s1.b, s2.b));
  const int o3 = Sign(Orient(s2.a, s2.b, s1.a)), o4 = Sign(Orient(s2.a, s2.b, s1.b));
  return o1 * o2 < 0 && o3 * o4 < 0;
}

}  // namespace fleetmap::geometry
