#include "central_planner/core/selection_index.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleetmap::planner {
namespace {

constexpr double kMaxCells = 1 << 20;
constexpr double kFirstDistanceBoxM = 0.5;  // Distance: the first square's half-side

}  // namespace

SegmentIndex::SegmentIndex(std::vector<geometry::Segment> segments, double cell_m)
    : segments_(std::move(segments)), bounds_(geometry::Box2::Empty()), cell_(cell_m) {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw std::invalid_argument("SegmentIndex: cell_m must be finite and > 0");
  }
  for (const geometry::Segment& s : segments_) {
    if (!s.a.allFinite() || !s.b.allFinite()) {
      throw std::invalid_argument("SegmentIndex: non-finite segment");
    }
    bounds_.Expand(geometry::BoundingBox(s));
  }
  if (segments_.empty()) {
    bounds_ = geometry::Box2{};
  }
  while ((bounds_.Width() / cell_ + 1.0) * (bounds_.Height() / cell_ + 1.0) > kMaxCells) {
    cell_ *= 2.0;
  }
  cols_ = static_cast<int>(std::floor(bounds_.Width() / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(bounds_.Height() / cell_)) + 1;
  cells_.assign(static_cast<std::size_t>(cols_) * rows_, {});
  for (std::uint32_t i = 0; i < segments_.size(); ++i) {
    int c0, r0, c1, r1;
    CellRange(geometry::BoundingBox(segments_[i]), c0, r0, c1, r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) cells_[Cell(c, r)].push_back(i);
    }
  }
}

void SegmentIndex::CellRange(const geometry::Box2& box, int& c0, int& r0, int& c1, int& r1) const {
  auto clamp_col = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - bounds_.min.x()) / cell_)), 0, cols_ - 1);
  };
  auto clamp_row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - bounds_.min.y()) / cell_)), 0, rows_ - 1);
  };
  c0 = clamp_col(box.min.x());
  c1 = clamp_col(box.max.x());
  r0 = clamp_row(box.min.y());
  r1 = clamp_row(box.max.y());
}

std::vector<std::uint32_t> SegmentIndex::Query(const geometry::Box2& box) const {
  std::vector<std::uint32_t> out;
  if (segments_.empty() || box.IsEmpty() || !box.Meets(bounds_)) return out;
  int c0, r0, c1, r1;
  CellRange(box, c0, r0, c1, r1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      for (std::uint32_t i : cells_[Cell(c, r)]) {
        if (box.Meets(geometry::BoundingBox(segments_[i]))) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

template <typename Fn>
bool SegmentIndex::Visit(const geometry::Box2& box, Fn&& fn) const {
  if (segments_.empty() || box.IsEmpty() || !box.Meets(bounds_)) return true;
  int c0, r0, c1, r1;
  CellRange(box, c0, r0, c1, r1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      for (const std::uint32_t i : cells_[Cell(c, r)])
        if (box.Meets(geometry::BoundingBox(segments_[i])) && !fn(i)) return false;
  return true;
}

bool SegmentIndex::Clear(const geometry::Vec2& a, const geometry::Vec2& b) const {
  const geometry::Segment query{a, b};
  return Visit(geometry::BoundingBox(query),
               [&](std::uint32_t i) { return !geometry::SegmentsIntersect(query, segments_[i]); });
}

double SegmentIndex::Distance(const geometry::Vec2& p, double cap) const {
  // Squares of half-side h growing to cap: a segment that meets no square of half-side h is
  // farther than h, so once the nearest within one is at most h it is the nearest of all
  // (the same minimum as one search of the whole cap, at a fraction of the segments).
  double h = std::isfinite(cap) && cap > 0.0 ? std::min(cap, kFirstDistanceBoxM) : cap;
  for (;; h = std::min(cap, 2.0 * h)) {
    const geometry::Box2 box{p - geometry::Vec2(h, h), p + geometry::Vec2(h, h)};
    double best = cap;  // a minimum: the visiting order and repeats do not change it
    Visit(box, [&](std::uint32_t i) {
      best = std::min(best, geometry::DistanceToSegment(p, segments_[i]));
      return true;
    });
    if (best <= h || !(h < cap)) return best;
  }
}

std::vector<geometry::Segment> BoundarySegments(const geometry::MultiPolygon& polygons) {
  std::vector<geometry::Segment> out;
  auto add_ring = [&](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) out.push_back(geometry::Edge(ring, i));
  };
  for (const geometry::Polygon& p : polygons) {
    add_ring(p.outer);
    for (const geometry::Ring& h : p.holes) add_ring(h);
  }
  return out;
}

SceneIndex BuildSceneIndex(const geometry::MultiPolygon& explored,
                           const std::vector<geometry::Segment>& full_edges,
                           const geometry::MultiPolygon& safe_region) {
  return SceneIndex{SegmentIndex(BoundarySegments(explored)), SegmentIndex(full_edges),
                    RegionIndex(explored), RegionIndex(safe_region)};
}

geometry::Vec2 PullBack(const geometry::Vec2& from, const geometry::Vec2& to, double back_m) {
  const geometry::Vec2 d = to - from;
  const double len = d.norm();
  if (len <= back_m) return from;
  return to - d * (back_m / len);
}

}  // namespace fleetmap::planner
