#pragma once
// The union map of paper sections 3 and 4: the union of every integrated visibility region
// V(q_k) in the world frame, with its boundary labelled FULL (walls seen) or FREE (the border
// of unexplored space). A FREE edge of one region that another region covers is no longer
// free. CGAL (exact kernel, Polygon_set_2) lives only in union_map.cpp behind this plain-double
// API (ARCHITECTURE.md "CGAL 5.5 ... what was measured here").
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::map {

struct UnionMapOptions {
  // Free edges shorter than this are ignored (the exploration's termination, issue 3 sec. 1).
  double min_free_edge_m = 0.3;
  // Nearly collinear boundary vertices within this distance are merged when simplifying.
  double simplify_tolerance_m = 0.01;
  // Regions are joined in batches; Add() only queues, the join happens on the next query.
  std::size_t max_batch = 64;
};

// A maximal FREE part of the union's boundary (consecutive free boundary edges form one
// chain). id is stable across queries while the edge is unchanged.
struct FreeEdge {
  std::uint64_t id = 0;
  std::vector<geometry::Vec2> chain;  // at least 2 points, along the boundary
  double length_m = 0.0;
  std::uint32_t robot_id = 0;          // robot whose region contributed it
  geometry::Vec2 Midpoint() const;     // the point halfway along the chain
};

enum class AddStatus : std::uint8_t { kAdded, kInvalidPolygon, kEmpty };

class UnionMap {
 public:
  explicit UnionMap(UnionMapOptions options = {});
  ~UnionMap();
  UnionMap(UnionMap&&) noexcept;
  UnionMap& operator=(UnionMap&&) noexcept;

  // Integrates one region (world frame; outer counter-clockwise, labels per edge).
  AddStatus Add(const geometry::LabelledPolygon& region, std::uint32_t robot_id);

  // The explored region: simple polygons with holes, doubles (rounded from the exact union
  // and cleaned so that every ring is simple).
  const geometry::MultiPolygon& Explored() const;
  // The union boundary with one label per edge (the labelled form of Explored()).
  const std::vector<geometry::LabelledPolygon>& Labelled() const;
  // FREE chains at least min_free_edge_m long.
  const std::vector<FreeEdge>& FreeEdges() const;
  std::vector<geometry::Segment> FullEdges() const;
  double ExploredArea() const;
  std::size_t RegionCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleetmap::map
