#pragma once
// Incremental rebuild of the reduced visibility graph of C_r- (visibility_graph.hpp) from one
// decision to the next. Between two decisions the safe region changes only near the regions
// added since, so most node pairs keep their answer (issue 3: decision time at 500 regions):
//  - a pair of nodes present in both graphs (same vertex, same ring neighbours) whose segment
//    meets no changed boundary edge (an edge, oriented with the region on its left, that is in
//    only one of the two regions) keeps its answer. Walking the segment from a node, whose
//    neighbourhood is the same in both regions, membership in the old and the new region can
//    first differ only at a point of a changed edge;
//  - a pair blocked by a proper crossing of a boundary edge stays blocked while that edge is in
//    the region, whatever changed elsewhere.
// So only the pairs with a new node, the visible or vertex-blocked pairs whose segment meets a
// changed edge and the pairs whose blocking edge left the region are tested again, and the graph
// is the one a rebuild from scratch gives (tests/unit/planner/paths/visibility_graph_memory_test).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "central_planner/core/segment_inside.hpp"
#include "shared/geometry/polygon.hpp"
#include "shared/geometry/tiled_erosion.hpp"

namespace fleetmap::planner {

// A node of the visibility graph: a reflex vertex and its two ring neighbours, with free space
// on the left of prev -> p -> next.
struct GraphNode {
  geometry::Vec2 p, prev, next;
};

// Orientation values (m^2) below this count as collinear in the reflex and tangent tests.
inline constexpr double kGraphOrientEps = 1e-12;

// A shortest path through `node` may arrive from or leave towards `q` only when the line from
// q does not enter the obstacle wedge at the node (both ring neighbours on one side).
inline bool Tangent(const GraphNode& node, const geometry::Vec2& q) {
  const auto orient = [](const geometry::Vec2& a, const geometry::Vec2& b,
                         const geometry::Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double o1 = orient(q, node.p, node.prev);
  const double o2 = orient(q, node.p, node.next);
  return !((o1 > kGraphOrientEps && o2 < -kGraphOrientEps) ||
           (o1 < -kGraphOrientEps && o2 > kGraphOrientEps));
}

// Node index pairs (i < j) joined by a graph edge.
using NodePairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// What the graph of one safe region knows about the next one's. Not thread-safe; one per
// decision maker (the in-process run, the planner service).
class VisibilityGraphMemory {
 public:
  // What the last Update did.
  struct Stats {
    std::size_t nodes = 0, new_nodes = 0;
    std::size_t changed_edges = 0;  // boundary edges added or removed since the last update
    std::size_t kept_pairs = 0;     // visible or blocked pairs taken over without a test
    std::size_t tested_pairs = 0;   // pairs tested against the region
  };

  VisibilityGraphMemory();
  ~VisibilityGraphMemory();
  VisibilityGraphMemory(const VisibilityGraphMemory&) = delete;
  VisibilityGraphMemory& operator=(const VisibilityGraphMemory&) = delete;

  // The mutually visible, bitangent pairs of `nodes` (sorted, i < j) in `region`, whose index
  // is `index`; remembers them for the next call. `region` must be the one `index` was built
  // on, and every node must lie in it.
  NodePairs Update(const std::vector<GraphNode>& nodes, const geometry::MultiPolygon& region,
                   const RegionIndex& index);
  const Stats& LastStats() const;
  // The tiles of the simplified inner copy that large regions take their nodes from
  // (VisibilityGraphOptions::simplify_above_vertices), kept for the next region's.
  geometry::ErosionTiles& NodeSourceTiles();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleetmap::planner
