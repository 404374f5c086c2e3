#include "central_planner/core/segment_inside.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "central_planner/core/path_planner.hpp"

namespace fleetmap::planner {

using geometry::Box2;
using geometry::Segment;
using geometry::Vec2;

namespace {

// Slack added around every edge's box before bucketing, so that touching points near a cell
// border are always found from both sides.
constexpr double kBucketSlackM = 1e-6;

// A cell's centre closer than this to an edge is not used as a reference point.
constexpr double kCentreClearanceM = 1e-6;

// geometry::Orient, inlined for the query loops (same expression, so the same value).
inline double Orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool Finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Parameter of p projected on a->b (|b - a| = len > 0).
double Project(const Vec2& a, const Vec2& b, double len, const Vec2& p) {
  return (p - a).dot(b - a) / (len * len);
}

// Where e crosses the horizontal line at y, by the half-open rule of the even-odd ray cast
// (an end point exactly at y counts on the side above); nullopt when it does not.
std::optional<double> CrossingX(const Segment& e, double y) {
  if ((e.a.y() > y) == (e.b.y() > y)) return std::nullopt;
  return e.a.x() + (y - e.a.y()) * (e.b.x() - e.a.x()) / (e.b.y() - e.a.y());
}

}  // namespace

RegionIndex::RegionIndex(const geometry::MultiPolygon& region) {
  for (const geometry::Polygon& polygon : region) {
    const auto add_ring = [this](const geometry::Ring& ring) {
      if (ring.size() < 3) throw std::invalid_argument("RegionIndex: ring with < 3 vertices");
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (!Finite(ring[i])) throw std::invalid_argument("RegionIndex: non-finite vertex");
        edges_.push_back(geometry::Edge(ring, i));
        bounds_.Expand(ring[i]);
      }
    };
    add_ring(polygon.outer);
    for (const geometry::Ring& hole : polygon.holes) add_ring(hole);
  }
  if (edges_.empty()) return;
  const double n = static_cast<double>(edges_.size());
  const double w = bounds_.Width() + 2 * kBucketSlackM, h = bounds_.Height() + 2 * kBucketSlackM;
  cell_ = std::max(std::sqrt(w * h / n) * 1.5, 1e-6);
  origin_ = bounds_.min - Vec2(kBucketSlackM, kBucketSlackM);
  nx_ = static_cast<long>(w / cell_) + 1;
  ny_ = static_cast<long>(h / cell_) + 1;
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  const auto for_cells = [this](const Segment& e, auto&& fn) {
    const CellRange r = RangeOf(geometry::BoundingBox(e, kBucketSlackM));
    for (long cy = r.y0; cy <= r.y1; ++cy)
      for (long cx = r.x0; cx <= r.x1; ++cx) fn(static_cast<std::size_t>(cy * nx_ + cx));
  };
  for (const Segment& e : edges_) for_cells(e, [&](std::size_t c) { ++counts[c + 1]; });
  for (std::size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
  offsets_ = counts;
  items_.resize(offsets_.back());
  for (std::uint32_t i = 0; i < edges_.size(); ++i)
    for_cells(edges_[i], [&](std::size_t c) { items_[counts[c]++] = i; });
  ComputeCellReferences();
}

void RegionIndex::ComputeCellReferences() {
  centre_inside_.assign(static_cast<std::size_t>(nx_ * ny_), kRefUnknown);
  std::vector<double> crossings;
  for (long cy = 0; cy < ny_; ++cy) {
    // The crossings of the line through the row's centres, each counted in the cell holding
    // its x (as RayCastInside counts them), sorted: a centre's parity is that of the
    // crossings to its right.
    const double y = CellCentre(0, cy).y();
    crossings.clear();
    for (long cx = 0; cx < nx_; ++cx)
      for (const std::uint32_t *it = CellBegin(cx, cy), *end = CellEnd(cx, cy); it != end; ++it) {
        const std::optional<double> x = CrossingX(edges_[*it], y);
        if (x && Column(*x) == cx) crossings.push_back(*x);
      }
    std::sort(crossings.begin(), crossings.end());
    std::size_t left = 0;  // crossings at or left of the centre
    for (long cx = 0; cx < nx_; ++cx) {
      const Vec2 c = CellCentre(cx, cy);
      while (left < crossings.size() && crossings[left] <= c.x()) ++left;
      bool clear = left == 0 || crossings[left - 1] != c.x();
      for (const std::uint32_t *it = CellBegin(cx, cy), *end = CellEnd(cx, cy); clear && it != end;
           ++it)
        clear = geometry::DistanceToSegment(c, edges_[*it]) > kCentreClearanceM;
      if (clear)
        centre_inside_[static_cast<std::size_t>(cy * nx_ + cx)] =
            static_cast<std::int8_t>((crossings.size() - left) % 2);
    }
  }
}

RegionIndex::CellRange RegionIndex::RangeOf(const Box2& box) const {
  return {Column(box.min.x()), Column(box.max.x()), Row(box.min.y()), Row(box.max.y())};
}

bool RegionIndex::OnBoundaryNear(const Vec2& p) const {
  const long cx = Column(p.x()), cy = Row(p.y());
  for (const std::uint32_t* it = CellBegin(cx, cy); it != CellEnd(cx, cy); ++it)
    if (geometry::DistanceToSegment(p, edges_[*it]) <= kTouchEpsM) return true;
  return false;
}

bool RegionIndex::Contains(const Vec2& p) const {
  if (edges_.empty() || !Finite(p)) return false;
  const Vec2 slack(kBucketSlackM, kBucketSlackM);
  if (!Box2{bounds_.min - slack, bounds_.max + slack}.Contains(p)) return false;
  if (OnBoundaryNear(p)) return true;
  // The parity at the cell's centre, flipped by every edge crossing the segment from p to it:
  // such an edge meets the cell, so it is bucketed there. A touching edge (an end point on the
  // segment, or p or the centre on its line) leaves it to the ray cast.
  const long cx = Column(p.x()), cy = Row(p.y());
  const std::int8_t ref = centre_inside_[static_cast<std::size_t>(cy * nx_ + cx)];
  if (ref == kRefUnknown) return RayCastInside(p);
  const Vec2 c = CellCentre(cx, cy);
  bool inside = ref == 1;
  for (const std::uint32_t *it = CellBegin(cx, cy), *end = CellEnd(cx, cy); it != end; ++it) {
    const Segment& e = edges_[*it];
    const double o1 = Orient(p, c, e.a), o2 = Orient(p, c, e.b);
    if ((o1 > 0.0 && o2 > 0.0) || (o1 < 0.0 && o2 < 0.0)) continue;
    const double o3 = Orient(e.a, e.b, p), o4 = Orient(e.a, e.b, c);
    if ((o3 > 0.0 && o4 > 0.0) || (o3 < 0.0 && o4 < 0.0)) continue;
    if (o1 == 0.0 || o2 == 0.0 || o3 == 0.0 || o4 == 0.0) return RayCastInside(p);
    inside = !inside;
  }
  return inside;
}

bool RegionIndex::RayCastInside(const Vec2& p) const {
  // Even-odd ray cast along p's row of cells, towards the nearer end of the row; a crossing is
  // counted only in the cell holding its x, so an edge bucketed in several cells counts once.
  // (p is not on the boundary, so both directions give the same parity.)
  const long cy = Row(p.y());
  const long from = Column(p.x());
  const bool towards_right = 2 * from >= nx_ - 1;  // fewer cells on the right
  bool inside = false;
  for (long cx = from; towards_right ? cx < nx_ : cx >= 0; cx += towards_right ? 1 : -1) {
    for (const std::uint32_t *it = CellBegin(cx, cy), *end = CellEnd(cx, cy); it != end; ++it) {
      const std::optional<double> x = CrossingX(edges_[*it], p.y());
      if (x && (towards_right ? *x > p.x() : *x < p.x()) && Column(*x) == cx) inside = !inside;
    }
  }
  return inside;
}

template <typename Fn>
bool RegionIndex::ForEdgesAlong(const Segment& s, Fn&& fn) const {
  const double x_lo = std::min(s.a.x(), s.b.x()), x_hi = std::max(s.a.x(), s.b.x());
  const double dx = s.b.x() - s.a.x();
  const bool steep = std::abs(dx) < 1e-12;
  for (long cx = Column(x_lo), cx1 = Column(x_hi); cx <= cx1; ++cx) {
    double y0 = std::min(s.a.y(), s.b.y()), y1 = std::max(s.a.y(), s.b.y());
    if (!steep) {
      const double cell_x0 = origin_.x() + static_cast<double>(cx) * cell_;
      const double xa = std::max(x_lo, cell_x0), xb = std::min(x_hi, cell_x0 + cell_);
      const double ya = s.a.y() + (xa - s.a.x()) * (s.b.y() - s.a.y()) / dx;
      const double yb = s.a.y() + (xb - s.a.x()) * (s.b.y() - s.a.y()) / dx;
      y0 = std::max(y0, std::min(ya, yb)) - kBucketSlackM;
      y1 = std::min(y1, std::max(ya, yb)) + kBucketSlackM;
    }
    for (long cy = Row(y0), cy1 = Row(y1); cy <= cy1; ++cy)
      for (const std::uint32_t *it = CellBegin(cx, cy), *end = CellEnd(cx, cy); it != end; ++it)
        if (!fn(*it)) return false;
  }
  return true;
}

bool RegionIndex::SegmentInside(const Segment& segment) const {
  return Contains(segment.a) && Contains(segment.b) && SegmentInsideKnownEnds(segment);
}

std::uint32_t RegionIndex::SegmentBlocker(const Segment& segment) const {
  const Vec2& a = segment.a;
  const Vec2& b = segment.b;
  const double len = (b - a).norm();
  if (len <= kTouchEpsM) return kSegmentInside;
  // Per-thread scratch, so that queries allocate nothing once warm and stay thread-safe.
  thread_local std::vector<double> contacts;
  thread_local std::vector<std::pair<double, double>> along;  // collinear overlaps with edges
  contacts.assign({0.0, 1.0});
  along.clear();
  const double t_eps = kTouchEpsM / len;
  std::uint32_t crossed = kSegmentInside;
  const bool clear = ForEdgesAlong(segment, [&](std::uint32_t i) {
    const Segment& e = edges_[i];
    const double d1 = Orient(a, b, e.a) / len, d2 = Orient(a, b, e.b) / len;
    const bool on1 = std::abs(d1) <= kTouchEpsM, on2 = std::abs(d2) <= kTouchEpsM;
    if (on1 && on2) {
      const double t1 = Project(a, b, len, e.a), t2 = Project(a, b, len, e.b);
      const double lo = std::max(0.0, std::min(t1, t2)), hi = std::min(1.0, std::max(t1, t2));
      if (lo <= hi + t_eps) {
        along.emplace_back(lo - t_eps, hi + t_eps);
        contacts.push_back(lo);
        contacts.push_back(hi);
      }
      return true;
    }
    for (const auto& [on, p] : {std::pair{on1, e.a}, std::pair{on2, e.b}}) {
      const double t = on ? Project(a, b, len, p) : -1.0;
      if (t >= -t_eps && t <= 1.0 + t_eps) contacts.push_back(std::clamp(t, 0.0, 1.0));
    }
    if (on1 || on2 || (d1 > 0) == (d2 > 0)) return true;
    const double elen = e.Length();
    const double ea = Orient(e.a, e.b, a) / elen, eb = Orient(e.a, e.b, b) / elen;
    if (std::abs(ea) <= kTouchEpsM || std::abs(eb) <= kTouchEpsM) return true;  // touches at an end
    if ((ea > 0) == (eb > 0)) return true;
    crossed = i;  // opposite sides: a proper crossing
    return false;
  });
  if (!clear) return crossed;
  std::sort(contacts.begin(), contacts.end());
  for (std::size_t k = 0; k + 1 < contacts.size(); ++k) {
    if ((contacts[k + 1] - contacts[k]) * len <= 1e-12) continue;
    const double t = 0.5 * (contacts[k] + contacts[k + 1]);
    const bool on_edge = std::any_of(along.begin(), along.end(), [t](const auto& iv) {
      return iv.first <= t && t <= iv.second;
    });
    if (!on_edge && !Contains(a + t * (b - a))) return kSegmentLeaves;
  }
  return kSegmentInside;
}

bool RegionIndex::IsAdmissible(const std::vector<Vec2>& path) const {
  if (path.empty()) return false;
  if (path.size() == 1) return Contains(path.front());
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!SegmentInside({path[i], path[i + 1]})) return false;
  return true;
}

bool SegmentInside(const geometry::MultiPolygon& region, const Segment& segment) {
  return RegionIndex(region).SegmentInside(segment);
}

bool IsAdmissible(const geometry::MultiPolygon& region, const std::vector<Vec2>& path) {
  return RegionIndex(region).IsAdmissible(path);
}

}  // namespace fleetmap::planner
