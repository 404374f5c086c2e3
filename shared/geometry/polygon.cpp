#include "shared/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace fleetmap::geometry {

void Box2::Expand(const Vec2& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Box2::Expand(const Box2& other) {
  if (other.IsEmpty()) return;
  Expand(other.min);
  Expand(other.max);
}

Box2 Box2::Empty() {
  const double inf = std::numeric_limits<double>::infinity();
  return {Vec2(inf, inf), Vec2(-inf, -inf)};
}

Box2 BoundingBox(const Segment& s, double slack) {
  Box2 box = Box2::Empty();
  box.Expand(s.a);
  box.Expand(s.b);
  box.min -= Vec2(slack, slack);
  box.max += Vec2(slack, slack);
  return box;
}

double SignedArea(const Ring& ring) {
  double twice = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

double Area(const Polygon& polygon) {
  double a = std::abs(SignedArea(polygon.outer));
  for (const Ring& h : polygon.holes) a -= std::abs(SignedArea(h));
  return a;
}

double Area(const MultiPolygon& polygons) {
  double a = 0.0;
  for (const Polygon& p : polygons) a += Area(p);
  return a;
}

double Perimeter(const Ring& ring) {
  double len = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) len += Edge(ring, i).Length();
  return len;
}

bool IsCounterClockwise(const Ring& ring) { return SignedArea(ring) > 0.0; }

Segment Edge(const Ring& ring, std::size_t i) { return {ring[i], ring[(i + 1) % ring.size()]}; }

namespace {

// Buckets edge indices in a uniform grid so that only nearby edges are compared.
class EdgeGrid {
 public:
  EdgeGrid(const Ring& ring, double cell) : cell_(cell), origin_(BoundingBox(ring).min) {}
  template <typename Fn>
  void ForCells(const Segment& s, Fn&& fn) const {
    const long xa = Key(s.a.x(), origin_.x()), xb = Key(s.b.x(), origin_.x());
    const long ya = Key(s.a.y(), origin_.y()), yb = Key(s.b.y(), origin_.y());
    const long x0 = std::min(xa, xb), x1 = std::max(xa, xb);
    const long y0 = std::min(ya, yb), y1 = std::max(ya, yb);
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) fn((x << 32) ^ (y & 0xffffffff));
  }
  std::unordered_map<long, std::vector<std::size_t>> cells;

 private:
  long Key(double v, double o) const { return static_cast<long>(std::floor((v - o) / cell_)); }
  double cell_;
  Vec2 origin_;
};

bool EdgesConflict(const Ring& ring, std::size_t i, std::size_t j) {
  const std::size_t n = ring.size();
  const Segment a = Edge(ring, i), b = Edge(ring, j);
  const bool adjacent = (j == (i + 1) % n) || (i == (j + 1) % n);
  if (!adjacent) return SegmentsIntersect(a, b);
  // Adjacent edges share one vertex; they conflict only when they fold back onto each other.
  const Segment& first = (j == (i + 1) % n) ? a : b;   // ends at the shared vertex
  const Segment& second = (j == (i + 1) % n) ? b : a;  // starts at it
  const Vec2 shared = first.b;
  const Vec2 pa = first.a;
  const Vec2 pb = second.b;
  if (std::abs(Orient(pa, shared, pb)) > 1e-18) return false;
  return (pa - shared).dot(pb - shared) > 0.0;
}

}  // namespace

bool IsSimple(const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 3 || std::abs(SignedArea(ring)) <= 0.0) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (ring[i] == ring[(i + 1) % n]) return false;
  const Box2 box = BoundingBox(ring);
  const double cell = std::max({box.Width(), box.Height(), 1e-9}) / std::sqrt(double(n)) + 1e-9;
  EdgeGrid grid(ring, cell);
  for (std::size_t i = 0; i < n; ++i) {
    bool conflict = false;
    grid.ForCells(Edge(ring, i), [&](long key) {
      auto& bucket = grid.cells[key];
      for (std::size_t j : bucket)
        if (!conflict && EdgesConflict(ring, i, j)) conflict = true;
      if (bucket.empty() || bucket.back() != i) bucket.push_back(i);
    });
    if (conflict) return false;
  }
  return true;
}

bool Contains(const Ring& ring, const Vec2& p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    // On the edge (within 1e-12): only possible inside the edge's box grown by that much.
    constexpr double kOn = 1e-12;
    const bool near_box = p.x() >= std::min(a.x(), b.x()) - kOn &&
                          p.x() <= std::max(a.x(), b.x()) + kOn &&
                          p.y() >= std::min(a.y(), b.y()) - kOn &&
                          p.y() <= std::max(a.y(), b.y()) + kOn;
    if (near_box && DistanceToSegment(p, {a, b}) <= kOn) return true;
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool Contains(const Polygon& polygon, const Vec2& p) {
  if (!Contains(polygon.outer, p)) return false;
  for (const Ring& h : polygon.holes) {
    if (Contains(h, p)) {
      // On a hole's boundary still counts as inside the polygon.
      bool on_boundary = false;
      for (std::size_t i = 0; i < h.size() && !on_boundary; ++i)
        on_boundary = DistanceToSegment(p, Edge(h, i)) <= 1e-12;
      if (!on_boundary) return false;
    }
  }
  return true;
}

bool Contains(const MultiPolygon& polygons, const Vec2& p) {
  return std::any_of(polygons.begin(), polygons.end(),
                     [&](const Polygon& poly) { return Contains(poly, p); });
}

Box2 BoundingBox(const Ring& ring) {
  Box2 box = Box2::Empty();
  for (const Vec2& p : ring) box.Expand(p);
  return box;
}

Box2 BoundingBox(const MultiPolygon& polygons) {
  Box2 box = Box2::Empty();
  for (const Polygon& p : polygons) box.Expand(BoundingBox(p.outer));
  return box;
}

Ring Transform(const Ring& ring, const Pose2& pose) {
  Ring out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) out.push_back(pose.Transform(p));
  return out;
}

Ring RemoveDegenerateVertices(const Ring& ring, double eps) {
  Ring out;
  for (const Vec2& p : ring)
    if (out.empty() || (p - out.back()).norm() > eps) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= eps) out.pop_back();
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() >= 3; ++i) {
      const Vec2& prev = out[(i + out.size() - 1) % out.size()];
      const Vec2& next = out[(i + 1) % out.size()];
      if (DistanceToSegment(out[i], {prev, next}) <= eps) {
        out.erase(out.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  return out;
}

namespace {
void DouglasPeucker(const Ring& pts, std::size_t first, std::size_t last, double tol,
                    std::vector<bool>& keep) {
  double worst = -1.0;
  std::size_t index = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = DistanceToSegment(pts[i], {pts[first], pts[last]});
    if (d > worst) {
      worst = d;
      index = i;
    }
  }
  if (worst > tol) {
    keep[index] = true;
    DouglasPeucker(pts, first, index, tol, keep);
    DouglasPeucker(pts, index, last, tol, keep);
  }
}
}  // namespace

Ring SimplifyRing(const Ring& ring, double tolerance) {
  const std::size_t n = ring.size();
  if (n <= 3) return ring;
  // Anchor on the vertex farthest from vertex 0 so the closed loop splits into two chains.
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i)
    if ((ring[i] - ring[0]).squaredNorm() > (ring[far] - ring[0]).squaredNorm()) far = i;
  Ring loop(ring.begin(), ring.end());
  loop.push_back(ring[0]);
  std::vector<bool> keep(loop.size(), false);
  keep[0] = keep[far] = keep[n] = true;
  DouglasPeucker(loop, 0, far, tolerance, keep);
  DouglasPeucker(loop, far, n, tolerance, keep);
  Ring out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(ring[i]);
  return out.size() >= 3 ? out : ring;
}

}  // namespace fleetmap::geometry
