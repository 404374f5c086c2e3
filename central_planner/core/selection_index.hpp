#pragma once
// A uniform grid over segments for the local geometric queries of candidate selection: line of
// sight inside the explored map (the segment from a candidate to a free edge, a landmark or a
// corner touches no boundary edge) and the distance d_l to the nearest full edge, each looking
// only at the segments near the query instead of the whole map.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "central_planner/core/segment_inside.hpp"
#include "shared/geometry/polygon.hpp"
#include "shared/geometry/segment.hpp"

namespace fleetmap::planner {

class SegmentIndex {
 public:
  // cell_m > 0; the cell grows when the grid would exceed about a million cells.
  // Throws std::invalid_argument on a non-positive cell size or a non-finite segment.
  explicit SegmentIndex(std::vector<geometry::Segment> segments, double cell_m = 1.0);

  const std::vector<geometry::Segment>& Segments() const { return segments_; }
  // Indices of the segments whose boxes meet `box`, ascending, without repeats.
  std::vector<std::uint32_t> Query(const geometry::Box2& box) const;
  // True when the closed segment [a, b] touches none of the segments.
  bool Clear(const geometry::Vec2& a, const geometry::Vec2& b) const;
  // min(distance from p to the nearest segment, cap); cap when none is within cap.
  double Distance(const geometry::Vec2& p, double cap) const;

 private:
  std::size_t Cell(int col, int row) const { return static_cast<std::size_t>(row) * cols_ + col; }
  void CellRange(const geometry::Box2& box, int& c0, int& r0, int& c1, int& r1) const;
  // Calls fn(i) for every segment whose box meets `box`, with repeats (no allocation, unlike
  // Query); stops when fn returns false. Returns false when stopped.
  template <typename Fn>
  bool Visit(const geometry::Box2& box, Fn&& fn) const;

  std::vector<geometry::Segment> segments_;
  geometry::Box2 bounds_;
  double cell_ = 1.0;
  int cols_ = 1;
  int rows_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
};

// Every edge of every ring (outer and holes) of the polygons.
std::vector<geometry::Segment> BoundarySegments(const geometry::MultiPolygon& polygons);

// The boundary of the explored map (for line of sight) and its full edges (for d_l), and the
// explored map and the safe region C_r- for point-in-region tests, indexed once per decision.
struct SceneIndex {
  SegmentIndex boundary;
  SegmentIndex full;
  RegionIndex explored;
  RegionIndex safe;
};

SceneIndex BuildSceneIndex(const geometry::MultiPolygon& explored,
                           const std::vector<geometry::Segment>& full_edges,
                           const geometry::MultiPolygon& safe_region);

// The point at distance `back_m` before `to` on the segment from `from` (or `from` itself when
// the segment is shorter): line-of-sight targets lying on the boundary are pulled inward.
geometry::Vec2 PullBack(const geometry::Vec2& from, const geometry::Vec2& to, double back_m);

}  // namespace fleetmap::planner
