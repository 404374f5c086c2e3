#include "central_planner/core/visibility_graph.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

#include "shared/geometry/polygon_ops.hpp"
#include "shared/geometry/tiled_erosion.hpp"

namespace fleetmap::planner {

using geometry::Vec2;

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t VertexCount(const geometry::MultiPolygon& region) {
  std::size_t n = 0;
  for (const geometry::Polygon& p : region) {
    n += p.outer.size();
    for (const geometry::Ring& h : p.holes) n += h.size();
  }
  return n;
}

// Distance from p to the box (0 inside). Never above |q - p| for a point q of the box, also in
// floating point (each step rounds monotonically), which the pruning in GoalLength relies on.
double BoxDistance(const geometry::Box2& box, const Vec2& p) {
  const auto gap = [](double v, double lo, double hi) {
    return v < lo ? lo - v : (v > hi ? v - hi : 0.0);
  };
  return Vec2(gap(p.x(), box.min.x(), box.max.x()), gap(p.y(), box.min.y(), box.max.y())).norm();
}

double PolylineLength(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) len += (path[i + 1] - path[i]).norm();
  return len;
}

}  // namespace

VisibilityGraphPlanner::VisibilityGraphPlanner(const geometry::MultiPolygon& safe_region,
                                               const VisibilityGraphOptions& options,
                                               VisibilityGraphMemory* memory)
    : index_(safe_region) {
  if (!(options.simplify_tolerance_m >= 0.0))
    throw std::invalid_argument("VisibilityGraphPlanner: negative simplify_tolerance_m");
  const double tol = options.simplify_tolerance_m;
  if (VertexCount(safe_region) > options.simplify_above_vertices && tol > 0.0) {
    const geometry::MultiPolygon simple = geometry::SimplifyRings(safe_region, tol);
    CollectNodes(memory != nullptr ? memory->NodeSourceTiles().Erode(simple, tol)
                                   : geometry::ErodeTiled(simple, tol));
  } else {
    CollectNodes(safe_region);
  }
  BuildEdges(memory != nullptr ? memory->Update(nodes_, safe_region, index_) : VisiblePairs());
  BuildBuckets();
}

void VisibilityGraphPlanner::CollectNodes(const geometry::MultiPolygon& source) {
  // Free space is on the left of every edge once outer rings run counter-clockwise and holes
  // clockwise; a right turn is then a reflex vertex.
  const auto add_ring = [this](geometry::Ring ring, bool outer) {
    if (geometry::IsCounterClockwise(ring) != outer) std::reverse(ring.begin(), ring.end());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Node node{ring[i], ring[(i + n - 1) % n], ring[(i + 1) % n]};
      const bool reflex = geometry::Orient(node.prev, node.p, node.next) < -kGraphOrientEps;
      if (reflex && index_.Contains(node.p)) nodes_.push_back(node);
    }
  };
  for (const geometry::Polygon& polygon : source) {
    add_ring(polygon.outer, true);
    for (const geometry::Ring& hole : polygon.holes) add_ring(hole, false);
  }
}

NodePairs VisibilityGraphPlanner::VisiblePairs() const {
  NodePairs pairs;
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    for (std::uint32_t j = i + 1; j < nodes_.size(); ++j) {
      const Node& u = nodes_[i];
      const Node& v = nodes_[j];
      if (!Tangent(u, v.p) || !Tangent(v, u.p)) continue;
      if (index_.SegmentInsideKnownEnds({u.p, v.p})) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

// `pairs` sorted, so every adjacency list is in increasing node order whichever way the pairs
// were found (the searches break ties by that order).
void VisibilityGraphPlanner::BuildEdges(const NodePairs& pairs) {
  adjacency_.assign(nodes_.size(), {});
  for (const auto& [i, j] : pairs) {
    const double len = (nodes_[j].p - nodes_[i].p).norm();
    adjacency_[i].emplace_back(j, len);
    adjacency_[j].emplace_back(i, len);
  }
  edge_count_ = pairs.size();
}

NodePairs VisibilityGraphPlanner::EdgePairs() const {
  NodePairs pairs;
  for (std::uint32_t i = 0; i < adjacency_.size(); ++i)
    for (const auto& [j, len] : adjacency_[i])
      if (i < j) pairs.emplace_back(i, static_cast<std::uint32_t>(j));
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<VisibilityGraphPlanner::Link> VisibilityGraphPlanner::VisibleNodes(
    const Vec2& q, bool tangent_only) const {
  std::vector<Link> links;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if ((tangent_only && !Tangent(nodes_[i], q)) ||
        !index_.SegmentInsideKnownEnds({q, nodes_[i].p}))
      continue;
    links.emplace_back(i, (nodes_[i].p - q).norm());
  }
  return links;
}

void VisibilityGraphPlanner::Search(const std::vector<Link>& start_links, const Vec2* target,
                                    const std::vector<Link>& goal_links, std::vector<double>& dist,
                                    std::vector<std::size_t>& parent) const {
  dist.assign(nodes_.size(), kInf);
  parent.assign(nodes_.size(), kNone);
  std::vector<double> to_goal(nodes_.size(), kInf);
  for (const auto& [i, len] : goal_links) to_goal[i] = len;
  const auto h = [&](std::size_t i) { return target ? (nodes_[i].p - *target).norm() : 0.0; };
  using Entry = std::pair<double, std::size_t>;  // f = g + h, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const auto& [i, len] : start_links) {
    if (len < dist[i]) {
      dist[i] = len;
      open.emplace(len + h(i), i);
    }
  }
  double best = kInf;  // best start-to-goal length through the graph (A* only)
  std::vector<bool> closed(nodes_.size(), false);
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    if (target && f >= best) break;
    closed[u] = true;
    best = std::min(best, dist[u] + to_goal[u]);
    for (const auto& [v, len] : adjacency_[u]) {
      if (closed[v] || dist[u] + len >= dist[v]) continue;
      dist[v] = dist[u] + len;
      parent[v] = u;
      open.emplace(dist[v] + h(v), v);
    }
  }
}

PathResult VisibilityGraphPlanner::ShortestPath(const Vec2& from, const Vec2& to) const {
  PathResult result;
  if (!index_.Contains(from)) return result.status = PathStatus::kStartOutside, result;
  if (!index_.Contains(to)) return result.status = PathStatus::kGoalOutside, result;
  if (index_.SegmentInsideKnownEnds({from, to})) {
    result.status = PathStatus::kFound;
    result.waypoints = {from, to};
    result.length_m = (to - from).norm();
    return result;
  }
  result = SearchPath(from, to, true);
  // The nodes of a large region come from a simplified copy, which may leave a pocket's
  // corners without a node and its few nodes without a bitangent edge out (seen on KTH
  // 0510035520: a goal reached by a straight hop from one side, not from the other). Links to
  // every node the ends see, tangent or not, still give an admissible path.
  if (!result.ok()) result = SearchPath(from, to, false);
  return result;
}

PathResult VisibilityGraphPlanner::SearchPath(const Vec2& from, const Vec2& to,
                                              bool tangent_links) const {
  PathResult result;
  const std::vector<Link> goal_links = VisibleNodes(to, tangent_links);
  if (goal_links.empty()) return result;
  std::vector<double> dist;
  std::vector<std::size_t> parent;
  Search(VisibleNodes(from, tangent_links), &to, goal_links, dist, parent);
  std::size_t last = kNone;
  double best = kInf;
  for (const auto& [i, len] : goal_links) {
    if (dist[i] + len < best) best = dist[i] + len, last = i;
  }
  if (last == kNone) return result;
  std::vector<Vec2> reversed{to};
  for (std::size_t i = last; i != kNone; i = parent[i]) reversed.push_back(nodes_[i].p);
  reversed.push_back(from);
  result.waypoints.assign(reversed.rbegin(), reversed.rend());
  result.status = PathStatus::kFound;
  result.length_m = PolylineLength(result.waypoints);
  return result;
}

void VisibilityGraphPlanner::BuildBuckets() {
  if (nodes_.empty()) return;
  geometry::Box2 all = geometry::Box2::Empty();
  for (const Node& node : nodes_) all.Expand(node.p);
  // About kNodesPerBucket nodes per cell on average.
  constexpr double kNodesPerBucket = 8.0;
  const double cells = std::max(1.0, static_cast<double>(nodes_.size()) / kNodesPerBucket);
  const double cell = std::max(std::sqrt(std::max(all.Width() * all.Height(), 1e-12) / cells), 1e-6);
  const auto nx = static_cast<std::size_t>(all.Width() / cell) + 1;
  const auto ny = static_cast<std::size_t>(all.Height() / cell) + 1;
  std::vector<std::vector<std::size_t>> grid(nx * ny);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto cx = std::min(nx - 1, static_cast<std::size_t>((nodes_[i].p.x() - all.min.x()) / cell));
    const auto cy = std::min(ny - 1, static_cast<std::size_t>((nodes_[i].p.y() - all.min.y()) / cell));
    grid[cy * nx + cx].push_back(i);
  }
  for (const std::vector<std::size_t>& members : grid) {
    if (members.empty()) continue;
    Bucket bucket{geometry::Box2::Empty(), bucket_nodes_.size(), bucket_nodes_.size() + members.size()};
    for (const std::size_t i : members) bucket.box.Expand(nodes_[i].p);
    bucket_nodes_.insert(bucket_nodes_.end(), members.begin(), members.end());
    buckets_.push_back(bucket);
  }
}

// The search distances from one start and GoalLength's scratch, kept across the goals.
class VisibilityGraphPlanner::Lengths final : public PathLengthQuery {
 public:
  Lengths(const VisibilityGraphPlanner& graph, const Vec2& from)
      : graph_(graph), from_(from), start_inside_(graph.index_.Contains(from)) {
    if (!start_inside_) return;
    std::vector<std::size_t> parent;
    graph.Search(graph.VisibleNodes(from, true), nullptr, {}, dist_, parent);
    scratch_.bucket_min_dist.assign(graph.buckets_.size(), kInf);
    for (std::size_t b = 0; b < graph.buckets_.size(); ++b) {
      const Bucket& bucket = graph.buckets_[b];
      for (std::size_t k = bucket.begin; k < bucket.end; ++k)
        scratch_.bucket_min_dist[b] =
            std::min(scratch_.bucket_min_dist[b], dist_[graph.bucket_nodes_[k]]);
    }
  }

  double Length(const Vec2& goal) override {
    return start_inside_ ? graph_.GoalLength(from_, goal, dist_, scratch_) : kInf;
  }

 private:
  const VisibilityGraphPlanner& graph_;
  Vec2 from_;
  bool start_inside_;
  std::vector<double> dist_;
  GoalScratch scratch_;
};

std::unique_ptr<PathLengthQuery> VisibilityGraphPlanner::LengthsFrom(const Vec2& from) const {
  return std::make_unique<Lengths>(*this, from);
}

double VisibilityGraphPlanner::GoalLength(const Vec2& from, const Vec2& goal,
                                          const std::vector<double>& dist,
                                          GoalScratch& scratch) const {
  if (!index_.Contains(goal)) return kInf;
  if (index_.SegmentInsideKnownEnds({from, goal})) return (goal - from).norm();
  // A path whose last corner is node i has length key_i = dist[i] + |goal - p_i| when the
  // segment p_i -> goal is inside, so the answer is the least key of a visible node reached
  // by the search and tangent from the goal (ShortestPath's min over the goal's links). Keys
  // are tested in increasing order, the first visible one wins; a bucket's nodes are keyed
  // only once its bound (least dist + box distance, <= every key in it) is due (best-first).
  const auto later = std::greater<Keyed>();
  scratch.buckets.clear();
  scratch.nodes.clear();
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    if (scratch.bucket_min_dist[b] == kInf) continue;
    scratch.buckets.emplace_back(scratch.bucket_min_dist[b] + BoxDistance(buckets_[b].box, goal), b);
  }
  std::make_heap(scratch.buckets.begin(), scratch.buckets.end(), later);
  while (true) {
    const double bound = scratch.buckets.empty() ? kInf : scratch.buckets.front().first;
    while (!scratch.nodes.empty() && scratch.nodes.front().first <= bound) {
      std::pop_heap(scratch.nodes.begin(), scratch.nodes.end(), later);
      const auto [key, i] = scratch.nodes.back();
      scratch.nodes.pop_back();
      if (index_.SegmentInsideKnownEnds({goal, nodes_[i].p})) return key;
    }
    if (scratch.buckets.empty()) return kInf;
    std::pop_heap(scratch.buckets.begin(), scratch.buckets.end(), later);
    const Bucket& bucket = buckets_[scratch.buckets.back().second];
    scratch.buckets.pop_back();
    for (std::size_t k = bucket.begin; k < bucket.end; ++k) {
      const std::size_t i = bucket_nodes_[k];
      if (dist[i] == kInf || !Tangent(nodes_[i], goal)) continue;
      scratch.nodes.emplace_back(dist[i] + (nodes_[i].p - goal).norm(), i);
      std::push_heap(scratch.nodes.begin(), scratch.nodes.end(), later);
    }
  }
}

}  // namespace fleetmap::planner
