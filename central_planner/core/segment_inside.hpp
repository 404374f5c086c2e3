#pragma once
// Exact-enough double predicates for admissibility (paper section 4: a path is admissible when
// every segment lies inside the safe region C_r-). RegionIndex buckets the region's boundary
// edges in a uniform grid so that point and segment queries touch only nearby edges, which
// keeps them fast on regions with thousands of edges (ARCHITECTURE.md, "Admissible paths").
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::planner {

// Distance (metres) under which a point counts as lying on a boundary edge or a segment's line.
inline constexpr double kTouchEpsM = 1e-9;

// A read-only spatial index over the boundary of a region (a closed set: its boundary belongs
// to it). Thread-safe for concurrent queries once built.
class RegionIndex {
 public:
  // Indexes every ring of `region`. Throws std::invalid_argument when a coordinate is not
  // finite or a ring has fewer than 3 vertices. An empty region contains nothing.
  explicit RegionIndex(const geometry::MultiPolygon& region);

  // True when p lies in the region or within kTouchEpsM of its boundary (even-odd over all
  // rings, so polygons must not overlap, as Clipper's output guarantees).
  bool Contains(const geometry::Vec2& p) const;
  // True when every point of the segment lies in the region. The segment may touch the
  // boundary and run along boundary edges (the collinear case is handled explicitly: such
  // overlaps count as inside); it must not properly cross any edge, and every piece between
  // consecutive contact points must be inside (tested at the piece's midpoint).
  bool SegmentInside(const geometry::Segment& segment) const;
  // SegmentInside for callers that already know Contains() holds for both endpoints (graph
  // nodes, a checked start or goal): skips the two endpoint point-in-region tests, which are
  // the costliest part of short queries. The answer is undefined when an endpoint is outside.
  bool SegmentInsideKnownEnds(const geometry::Segment& segment) const {
    return SegmentBlocker(segment) == kSegmentInside;
  }
  // SegmentInsideKnownEnds that says why a segment is not inside: kSegmentInside, the index
  // (in ring order) of a boundary edge it properly crosses, or kSegmentLeaves when it crosses
  // none but a piece between two contact points lies outside (it leaves through a vertex).
  static constexpr std::uint32_t kSegmentInside = 0xffffffffu;
  static constexpr std::uint32_t kSegmentLeaves = 0xfffffffeu;
  std::uint32_t SegmentBlocker(const geometry::Segment& segment) const;
  // True when the polyline has at least one point and each of its segments is inside.
  bool IsAdmissible(const std::vector<geometry::Vec2>& path) const;

  const geometry::Box2& Bounds() const { return bounds_; }
  std::size_t EdgeCount() const { return edges_.size(); }

 private:
  struct CellRange {
    long x0, x1, y0, y1;
  };
  CellRange RangeOf(const geometry::Box2& box) const;
  // Defined here so that the hot query loops inline them.
  long Column(double x) const {
    return std::clamp(static_cast<long>(std::floor((x - origin_.x()) / cell_)), 0L, nx_ - 1);
  }
  long Row(double y) const {
    return std::clamp(static_cast<long>(std::floor((y - origin_.y()) / cell_)), 0L, ny_ - 1);
  }
  const std::uint32_t* CellBegin(long cx, long cy) const {
    return items_.data() + offsets_[static_cast<std::size_t>(cy * nx_ + cx)];
  }
  const std::uint32_t* CellEnd(long cx, long cy) const {
    return items_.data() + offsets_[static_cast<std::size_t>(cy * nx_ + cx) + 1];
  }
  bool OnBoundaryNear(const geometry::Vec2& p) const;
  // Even-odd parity of p by a ray along its row of cells (p not on the boundary).
  bool RayCastInside(const geometry::Vec2& p) const;
  // The parity at every cell's centre, for Contains to count only the crossings between p
  // and its cell's centre: kRefUnknown where a centre is too close to an edge to be used.
  void ComputeCellReferences();
  geometry::Vec2 CellCentre(long cx, long cy) const {
    return origin_ + geometry::Vec2((static_cast<double>(cx) + 0.5) * cell_,
                                    (static_cast<double>(cy) + 0.5) * cell_);
  }
  static constexpr std::int8_t kRefUnknown = -1;
  // Calls fn(edge index) for every edge bucketed in a cell the segment passes through, with
  // repeats; stops early when fn returns false. Returns false when stopped.
  template <typename Fn>
  bool ForEdgesAlong(const geometry::Segment& s, Fn&& fn) const;

  std::vector<geometry::Segment> edges_;
  geometry::Box2 bounds_ = geometry::Box2::Empty();
  geometry::Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<std::uint32_t> offsets_;  // CSR: cell c holds items_[offsets_[c], offsets_[c+1])
  std::vector<std::uint32_t> items_;
  std::vector<std::int8_t> centre_inside_;  // per cell: 1 inside, 0 outside, kRefUnknown
};

}  // namespace fleetmap::planner
