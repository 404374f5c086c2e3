#pragma once
// Hand-built scenes for the selection tests: a rectangular corridor explored so far, FULL
// walls along its long sides and FREE ends, its safe region, and a fake path planner that
// answers with straight lines when the segment stays in the safe region (the real planner is
// tested with the paths library; here only the layer above it is under test).
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/selection_scene.hpp"

namespace fleetmap::planner::testing {

inline geometry::Ring Rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Straight-line paths inside one region (both ends inside, no proper crossing of its
// boundary); infinity otherwise. `reachable` false makes every goal unreachable. With
// `detour` > 0 a path's length is its straight line times 1 + detour * h(goal), h a fixed
// pseudo-random value in [0, 1) of the goal, as if it had to go round something.
class StraightLinePlanner : public PathPlanner {
 public:
  explicit StraightLinePlanner(geometry::MultiPolygon region, bool reachable = true,
                               double detour = 0.0)
      : region_(std::move(region)), reachable_(reachable), detour_(detour) {}

  PathResult ShortestPath(const geometry::Vec2& from, const geometry::Vec2& to) const override {
    ++path_calls;
    PathResult out;
    if (!reachable_ || !geometry::Contains(region_, from) || !geometry::Contains(region_, to)) {
      out.status = PathStatus::kNoPath;
      return out;
    }
    const geometry::Segment s{from, to};
    for (const geometry::Polygon& p : region_) {
      std::vector<const geometry::Ring*> rings{&p.outer};
      for (const geometry::Ring& h : p.holes) rings.push_back(&h);
      for (const geometry::Ring* r : rings) {
        for (std::size_t i = 0; i < r->size(); ++i) {
          if (geometry::SegmentsCrossProperly(s, geometry::Edge(*r, i))) return out;
        }
      }
    }
    out.status = PathStatus::kFound;
    out.waypoints = {from, to};
    const double h = std::sin(12.9898 * to.x() + 78.233 * to.y()) * 43758.5453;
    out.length_m = (to - from).norm() * (1.0 + detour_ * (h - std::floor(h)));
    return out;
  }

  // Counts the queries and the goals asked, then answers by ShortestPath.
  class CountingLengths final : public PathLengthQuery {
   public:
    CountingLengths(const StraightLinePlanner& planner, const geometry::Vec2& from)
        : planner_(planner), from_(from) {}
    double Length(const geometry::Vec2& goal) override {
      ++planner_.length_goals;
      const PathResult r = planner_.ShortestPath(from_, goal);
      return r.ok() ? r.length_m : std::numeric_limits<double>::infinity();
    }

   private:
    const StraightLinePlanner& planner_;
    geometry::Vec2 from_;
  };

  std::unique_ptr<PathLengthQuery> LengthsFrom(const geometry::Vec2& from) const override {
    ++length_queries;
    return std::make_unique<CountingLengths>(*this, from);
  }

  std::string Name() const override { return "straight_line_fake"; }

  mutable int path_calls = 0;
  mutable int length_queries = 0;  // LengthsFrom calls
  mutable int length_goals = 0;    // goals asked of them

 private:
  geometry::MultiPolygon region_;
  bool reachable_;
  double detour_;
};

// Everything a SelectionScene refers to, kept alive together.
struct SceneData {
  geometry::MultiPolygon explored;
  std::vector<geometry::LabelledPolygon> labelled;
  std::vector<map::FreeEdge> free_edges;
  std::vector<geometry::Segment> full_edges;
  std::vector<messages::MapLandmark> landmarks;
  geometry::MultiPolygon safe_region;
  std::unique_ptr<StraightLinePlanner> planner;

  SelectionScene Scene() const {
    return SelectionScene{explored,  labelled,    free_edges, full_edges,
                          landmarks, safe_region, *planner};
  }
};

// The corridor [0, length] x [0, width]: bottom and top walls FULL, both ends FREE (left end
// id 1, right end id 2); safe region eroded by `erosion` (a rectangle, exact for a box).
inline SceneData Corridor(double length = 10.0, double width = 4.0, double erosion = 0.3,
                          bool reachable = true, double detour = 0.0) {
  SceneData d;
  d.explored = {geometry::Polygon{Rect(0, 0, length, width), {}}};
  using geometry::EdgeKind;
  geometry::LabelledPolygon lp;
  lp.outer.vertices = Rect(0, 0, length, width);
  lp.outer.kinds = {EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFree};
  d.labelled = {lp};
  map::FreeEdge left;
  left.id = 1;
  left.chain = {{0, width}, {0, 0}};
  left.length_m = width;
  map::FreeEdge right;
  right.id = 2;
  right.chain = {{length, 0}, {length, width}};
  right.length_m = width;
  d.free_edges = {left, right};
  d.full_edges = {{{0, 0}, {length, 0}}, {{length, width}, {0, width}}};
  d.safe_region = {
      geometry::Polygon{Rect(erosion, erosion, length - erosion, width - erosion), {}}};
  d.planner = std::make_unique<StraightLinePlanner>(d.safe_region, reachable, detour);
  return d;
}

}  // namespace fleetmap::planner::testing
