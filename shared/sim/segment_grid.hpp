#pragma once
// A uniform-grid index over line segments for exact first-hit ray casting, the simulated
// laser's inner loop. Each segment is registered in every cell its (slightly inflated) box
// touches; a ray visits the cells it crosses in order (Amanatides and Woo, "A fast voxel
// traversal algorithm for ray tracing", Eurographics 1987) and tests only their segments.
// The answer is the same double a brute-force minimum over all segments with
// geometry::RayHit gives: the same predicate, over a candidate set that always holds the
// nearest segment (cells are inflated, so a hit on a cell border or grid vertex is found in
// every cell sharing it).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/geometry/polygon.hpp"
#include "shared/geometry/segment.hpp"

namespace fleetmap::sim {

class SegmentGrid {
 public:
  // cell_size_m <= 0 picks a size automatically: about one segment per cell on average over
  // the bounding box, bounded so that the grid has at most ~4 million cells.
  explicit SegmentGrid(std::vector<geometry::Segment> segments, double cell_size_m = 0.0);

  // Distance along the unit direction `dir` from `origin` to the first segment, or
  // `max_range` when nothing is hit closer. Throws std::invalid_argument on a non-finite
  // origin or direction, or a negative max_range.
  double CastRay(const geometry::Vec2& origin, const geometry::Vec2& dir, double max_range) const;

  const std::vector<geometry::Segment>& segments() const { return segments_; }
  double cell_size() const { return cell_; }
  std::size_t cols() const { return cols_; }
  std::size_t rows() const { return rows_; }
  // Total number of (cell, segment) registrations, for tuning.
  std::size_t NumEntries() const { return items_.size(); }

 private:
  void Build();
  std::size_t CellIndex(std::size_t col, std::size_t row) const { return row * cols_ + col; }
  geometry::Box2 CellBox(std::size_t col, std::size_t row, double inflate) const;
  double Traverse(const geometry::Vec2& origin, const geometry::Vec2& dir, double t_enter,
                  double t_leave, double max_range) const;

  std::vector<geometry::Segment> segments_;
  geometry::Box2 box_ = geometry::Box2::Empty();
  double cell_ = 1.0;
  double inflate_ = 0.0;
  std::size_t cols_ = 0;
  std::size_t rows_ = 0;
  std::vector<std::uint32_t> starts_;  // CSR: cell c holds items_[starts_[c] .. starts_[c+1])
  std::vector<std::uint32_t> items_;
};

}  // namespace fleetmap::sim
