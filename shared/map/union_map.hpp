#pragma once
// The union map of paper sections 3 and 4: the union of every integrated visibility region
// V(q_k) in the world frame, with its boundary labelled FULL (walls seen) or FREE (the border
// of unexplored space). A FREE edge of one region that another region covers is no longer
// free. CGAL (exact kernel, Polygon_set_2) lives only in union_map.cpp behind this plain-double
// API (ARCHITECTURE.md "CGAL 5.5 ... what was measured here").
//
// How it works: Add() validates and queues. The next query joins the queue, max_batch regions
// at a time, into the exact union (member Polygon_set_2::join over the batch), labels every
// union boundary edge by the input edges it lies on (CGAL::box_intersection_d and an exact
// on-segment test: FULL if any containing edge is FULL, else FREE), rounds to doubles,
// merges nearly collinear vertices, cleans the rings with Clipper so every ring is simple, and
// rebuilds the exact union from the cleaned rings. Before the labelling, the strips behind the
// batch's close FULL edges are cut out (UnionMapOptions::carve_*). The cleaned labelled
// boundary is the input of the next batch, so the map's size follows the building, not the
// number of observations.
// Not thread-safe: queries are const but may integrate queued regions.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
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
  // Rings (pockets, slivers) with less area than this are dropped after rounding.
  double min_ring_area_m2 = 1e-4;
  // A free chain keeps the id of the previous query's chain whose two ends lie this close.
  double id_match_tolerance_m = 0.02;
  // Walls seen take back free space claimed over them (docs/benchmark.md, problem 10): the
  // strip from carve_from_m to carve_to_m behind every FULL edge at least carve_min_edge_m
  // long, both of whose ends lie within carve_range_m of the region's viewpoint, is cut out of
  // the union after the region's batch is joined; the strip's sides are FULL. A thin wall that
  // fell between two far beams, seen later from close by, then bounds the map. The strip lies
  // inside a 5 cm wall; the range keeps the error of a heading estimate small across it.
  // carve_to_m <= carve_from_m: off. Regions added without a viewpoint cut nothing.
  double carve_from_m = 0.02;
  double carve_to_m = 0.05;
  double carve_min_edge_m = 0.1;
  double carve_range_m = 3.0;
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

const char* ToString(AddStatus status);

// Counters and timings of the integration, for benchmarks and tests.
struct UnionMapStats {
  std::size_t batches = 0;           // joins performed
  std::size_t last_exact_vertices = 0;  // vertices of the last exact union, before cleaning
  std::size_t vertices = 0;          // vertices of the cleaned union
  std::size_t unlabelled_pieces = 0;  // boundary pieces no input edge covered (expect 0)
  double join_ms = 0.0;              // cumulative time in Polygon_set_2::join and the carving
  double label_ms = 0.0;             // cumulative time labelling the exact boundary
  double clean_ms = 0.0;             // cumulative time rounding, simplifying, cleaning
  double rebuild_ms = 0.0;           // cumulative time rebuilding the exact set
};

// Everything a UnionMap holds once its queue is joined (issue 5: the planner's snapshot): the
// cleaned labelled union with the robot of every edge, and the free chains with their ids.
// UnionMap::FromState(State()) is the same map, edge for edge and id for id.
struct UnionMapState {
  std::vector<geometry::LabelledPolygon> polygons;
  // Per polygon, per ring (outer first, then the holes), the robot of each edge.
  std::vector<std::vector<std::vector<std::uint32_t>>> edge_robots;
  std::vector<FreeEdge> free_edges;
  std::vector<FreeEdge> short_free_edges;
  std::uint64_t next_id = 1;
  std::size_t regions = 0;
};

class UnionMap {
 public:
  // Throws std::invalid_argument on negative or non-finite options or max_batch 0.
  explicit UnionMap(UnionMapOptions options = {});
  ~UnionMap();
  UnionMap(UnionMap&&) noexcept;
  UnionMap& operator=(UnionMap&&) noexcept;

  // Integrates one region (world frame; outer counter-clockwise, labels per edge) sensed from
  // `viewpoint` (the robot's position, for the carving of UnionMapOptions) when given.
  AddStatus Add(const geometry::LabelledPolygon& region, std::uint32_t robot_id,
                std::optional<geometry::Vec2> viewpoint = std::nullopt);

  // The explored region: simple polygons with holes, doubles (rounded from the exact union
  // and cleaned so that every ring is simple).
  const geometry::MultiPolygon& Explored() const;
  // The union boundary with one label per edge (the labelled form of Explored()).
  const std::vector<geometry::LabelledPolygon>& Labelled() const;
  // Per polygon of Explored(): the robot whose regions contributed most of its boundary.
  const std::vector<std::uint32_t>& PolygonRobots() const;
  // FREE chains at least min_free_edge_m long.
  const std::vector<FreeEdge>& FreeEdges() const;
  // FREE chains shorter than min_free_edge_m (for the termination report: "too small").
  const std::vector<FreeEdge>& ShortFreeEdges() const;
  std::vector<geometry::Segment> FullEdges() const;
  double ExploredArea() const;
  // Regions accepted by Add(), integrated or still queued.
  std::size_t RegionCount() const;
  // Regions queued and not yet joined.
  std::size_t PendingCount() const;
  // Integrates the queue now (every query does this implicitly).
  void Flush() const;
  const UnionMapStats& Stats() const;
  // The joined state (flushes first).
  UnionMapState State() const;
  // The map `state` describes. Throws std::invalid_argument when its per-edge sizes disagree
  // or a ring is not a valid polygon ring.
  static UnionMap FromState(UnionMapOptions options, const UnionMapState& state);
  const UnionMapOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleetmap::map
