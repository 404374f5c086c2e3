#pragma once
// The exact shortest-path planner of the safe region (paper section 4, admissible paths): the
// reduced visibility graph (Lozano-Perez and Wesley 1979; de Berg et al., "Computational
// Geometry", chapter 15). Shortest paths in a polygonal domain bend only at reflex vertices,
// so the nodes are the reflex vertices (concave seen from the free side) of the outer rings
// and holes, and the edges the mutually visible, bitangent node pairs. Queries link start and
// goal to the nodes they see and run A* (ShortestPath) or one Dijkstra (LengthsFrom).
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/segment_inside.hpp"
#include "central_planner/core/visibility_graph_memory.hpp"

namespace fleetmap::planner {

// Options of VisibilityGraphPlanner.
struct VisibilityGraphOptions {
  // Regions with more vertices than this take their graph nodes from a simplified inner copy
  // (Douglas-Peucker with simplify_tolerance_m, then eroded by the same distance), so the
  // graph stays small (ARCHITECTURE.md: 21 s to build on 17k vertices). Visibility is always
  // tested against the exact region, so paths stay admissible; they may be up to a few
  // centimetres per corner longer than the exact shortest. Smaller regions use every vertex.
  std::size_t simplify_above_vertices = 4000;
  double simplify_tolerance_m = 0.02;
};

// Visibility-graph planner over one fixed region; const queries are thread-safe.
class VisibilityGraphPlanner final : public PathPlanner {
 public:
  // Builds the graph, from scratch or, given `memory`, from what it kept of the last region it
  // saw (the same graph, faster when the region changed only in places), and updates `memory`.
  // Throws std::invalid_argument on a region RegionIndex rejects or on a negative tolerance.
  explicit VisibilityGraphPlanner(const geometry::MultiPolygon& safe_region,
                                  const VisibilityGraphOptions& options = {},
                                  VisibilityGraphMemory* memory = nullptr);

  PathResult ShortestPath(const geometry::Vec2& from, const geometry::Vec2& to) const override;
  // One Dijkstra from `from` over the graph, then each goal's length from the search distances.
  std::unique_ptr<PathLengthQuery> LengthsFrom(const geometry::Vec2& from) const override;
  std::string Name() const override { return "visibility_graph"; }

  std::size_t NodeCount() const { return nodes_.size(); }
  std::size_t EdgeCount() const { return edge_count_; }
  // Every graph edge as a node index pair (i < j), sorted; for tests and benchmarks.
  NodePairs EdgePairs() const;
  const RegionIndex& Index() const { return index_; }

 private:
  using Node = GraphNode;
  using Link = std::pair<std::size_t, double>;  // node index, length
  // Nodes grouped by a coarse grid, so that GoalLength can bound the candidate keys of a whole
  // group from its box and skip groups that cannot hold a goal's last corner.
  struct Bucket {
    geometry::Box2 box;                 // tight box of the bucket's nodes
    std::size_t begin = 0, end = 0;     // range in bucket_nodes_
  };
  using Keyed = std::pair<double, std::size_t>;  // lower bound or exact key, index
  class Lengths;  // LengthsFrom's query
  // Per-query scratch of GoalLength, reused across goals.
  struct GoalScratch {
    std::vector<double> bucket_min_dist;  // smallest search distance of each bucket's nodes
    std::vector<Keyed> buckets, nodes;    // min-heaps
  };

  void CollectNodes(const geometry::MultiPolygon& source);
  // The bitangent, mutually visible node pairs, tested one by one.
  NodePairs VisiblePairs() const;
  void BuildEdges(const NodePairs& pairs);
  // The nodes q sees (only those it is tangent to, when tangent_only).
  std::vector<Link> VisibleNodes(const geometry::Vec2& q, bool tangent_only) const;
  // A* from `from` to `to` over the graph, the ends linked to the nodes they see (tangent
  // links only, or every visible node); kNoPath when the search does not reach the goal.
  PathResult SearchPath(const geometry::Vec2& from, const geometry::Vec2& to,
                        bool tangent_links) const;
  void BuildBuckets();
  // The length of the shortest path from `from` to `goal` given the search distances `dist`
  // from `from` (infinity when unreachable).
  double GoalLength(const geometry::Vec2& from, const geometry::Vec2& goal,
                    const std::vector<double>& dist, GoalScratch& scratch) const;
  // Dijkstra (A* towards `target` when given) from the links of the start.
  void Search(const std::vector<Link>& start_links, const geometry::Vec2* target,
              const std::vector<Link>& goal_links, std::vector<double>& dist,
              std::vector<std::size_t>& parent) const;

  RegionIndex index_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Link>> adjacency_;
  std::size_t edge_count_ = 0;
  std::vector<Bucket> buckets_;
  std::vector<std::size_t> bucket_nodes_;
};

}  // namespace fleetmap::planner
