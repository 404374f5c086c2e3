#pragma once
// The safe region and admissible paths of paper section 4: C_r-, the explored union shrunk by
// the robot radius, is safe for navigation; a path is admissible when every segment lies
// inside C_r-. Shortest admissible paths come from an exact visibility graph over the safe
// region's reflex vertices (default) or, selectable, from OMPL with an exact motion validator.
// CGAL, Clipper and OMPL stay inside the .cpp files.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::geometry {
class ErosionTiles;
}  // namespace fleetmap::geometry

namespace fleetmap::planner {

struct SafeRegionOptions {
  double robot_radius_m = 0.25;
  double margin_m = 0.05;  // extra clearance beyond the radius (tested in the unit tests)
};

// C_r-(explored): erosion by radius + margin (Clipper, round joins), tile by tile
// (geometry/tiled_erosion.hpp), reusing and updating `tiles` when given (the same region,
// faster when the map changed only in places).
geometry::MultiPolygon ComputeSafeRegion(const geometry::MultiPolygon& explored,
                                         const SafeRegionOptions& options,
                                         geometry::ErosionTiles* tiles = nullptr);

// True when the whole segment lies in the region (boundary contact allowed; running along a
// boundary edge handled explicitly).
bool SegmentInside(const geometry::MultiPolygon& region, const geometry::Segment& segment);
// True when every segment of the polyline lies in the region.
bool IsAdmissible(const geometry::MultiPolygon& region, const std::vector<geometry::Vec2>& path);

enum class PathStatus : std::uint8_t { kFound, kStartOutside, kGoalOutside, kNoPath };
const char* ToString(PathStatus status);

struct PathResult {
  PathStatus status = PathStatus::kNoPath;
  std::vector<geometry::Vec2> waypoints;  // start ... goal, admissible when kFound
  double length_m = 0.0;
  bool ok() const { return status == PathStatus::kFound; }
};

// Admissible path lengths from one fixed start, asked goal by goal, for callers that need the
// lengths of only some of their goals (the selection's bounded step 1). Valid while the planner
// that made it lives.
class PathLengthQuery {
 public:
  virtual ~PathLengthQuery() = default;
  // The shortest admissible path length from the start to `goal`; infinity when unreachable.
  virtual double Length(const geometry::Vec2& goal) = 0;
};

// Shortest admissible paths inside one fixed safe region.
class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  virtual PathResult ShortestPath(const geometry::Vec2& from, const geometry::Vec2& to) const = 0;
  // Lengths from `from`, goal by goal. The default calls ShortestPath per goal; the visibility
  // graph runs one Dijkstra from `from` here and answers each goal from it.
  virtual std::unique_ptr<PathLengthQuery> LengthsFrom(const geometry::Vec2& from) const;
  // Path lengths from one start to many goals (infinity where unreachable), by LengthsFrom.
  std::vector<double> PathLengths(const geometry::Vec2& from,
                                  const std::vector<geometry::Vec2>& goals) const;
  virtual std::string Name() const = 0;
};

enum class PathPlannerKind : std::uint8_t { kVisibilityGraph, kOmplRrtConnect, kOmplPrmStar };
// Stable names for configs and reports: "visibility_graph", "ompl_rrt_connect", "ompl_prm_star".
const char* ToString(PathPlannerKind kind);

struct PathPlannerOptions {
  PathPlannerKind kind = PathPlannerKind::kVisibilityGraph;
  double ompl_time_limit_s = 0.05;  // per query
  std::uint64_t seed = 1;           // OMPL's RNG seed, for reproducible runs
  double simplify_tolerance_m = 0.02;  // safe region simplified before the graph is built
  // The graph simplifies only regions with more vertices than this (graph nodes from the
  // simplified inner copy, visibility always tested on the exact region; see
  // visibility_graph.hpp). Smaller regions give exact shortest paths.
  std::size_t simplify_above_vertices = 4000;
};

class VisibilityGraphMemory;

// Builds a planner for `safe_region`. The visibility graph reuses and updates `memory` when
// given (the same graph, built faster from the last region's; visibility_graph_memory.hpp).
// Throws std::invalid_argument on a bad region or options.
std::unique_ptr<PathPlanner> MakePathPlanner(const geometry::MultiPolygon& safe_region,
                                             const PathPlannerOptions& options = {},
                                             VisibilityGraphMemory* memory = nullptr);

}  // namespace fleetmap::planner
