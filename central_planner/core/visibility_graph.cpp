#include "central_planner/core/visibility_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::planner {

using geometry::Vec2;

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Orientation values (m^2) below this count as collinear in the reflex and tangent tests.
constexpr double kOrientEps = 1e-12;

std::size_t VertexCount(const geometry::MultiPolygon& region) {
  std::size_t n = 0;
  for (const geometry::Polygon& p : region) {
    n += p.outer.size();
    for (const geometry::Ring& h : p.holes) n += h.size();
  }
  return n;
}

double PolylineLength(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) len += (path[i + 1] - path[i]).norm();
  return len;
}

}  // namespace

VisibilityGraphPlanner::VisibilityGraphPlanner(const geometry::MultiPolygon& safe_region,
                                               const VisibilityGraphOptions& options)
    : index_(safe_region) {
  if (!(options.simplify_tolerance_m >= 0.0))
    throw std::invalid_argument("VisibilityGraphPlanner: negative simplify_tolerance_m");
  const double tol = options.simplify_tolerance_m;
  if (VertexCount(safe_region) > options.simplify_above_vertices && tol > 0.0) {
    CollectNodes(geometry::Offset(geometry::SimplifyPolygons(safe_region, tol), -tol));
  } else {
    CollectNodes(safe_region);
  }
  BuildEdges();
}

void VisibilityGraphPlanner::CollectNodes(const geometry::MultiPolygon& source) {
  // Free space is on the left of every edge once outer rings run counter-clockwise and holes
  // clockwise; a right turn is then a reflex vertex.
  const auto add_ring = [this](geometry::Ring ring, bool outer) {
    if (geometry::IsCounterClockwise(ring) != outer) std::reverse(ring.begin(), ring.end());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Node node{ring[i], ring[(i + n - 1) % n], ring[(i + 1) % n]};
      if (geometry::Orient(node.prev, node.p, node.next) < -kOrientEps && index_.Contains(node.p))
        nodes_.push_back(node);
    }
  };
  for (const geometry::Polygon& polygon : source) {
    add_ring(polygon.outer, true);
    for (const geometry::Ring& hole : polygon.holes) add_ring(hole, false);
  }
}

bool VisibilityGraphPlanner::Tangent(const Node& node, const Vec2& q) {
  const double o1 = geometry::Orient(q, node.p, node.prev);
  const double o2 = geometry::Orient(q, node.p, node.next);
  return !((o1 > kOrientEps && o2 < -kOrientEps) || (o1 < -kOrientEps && o2 > kOrientEps));
}

void VisibilityGraphPlanner::BuildEdges() {
  adjacency_.assign(nodes_.size(), {});
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      const Node& u = nodes_[i];
      const Node& v = nodes_[j];
      if (!Tangent(u, v.p) || !Tangent(v, u.p)) continue;
      if (!index_.SegmentInside({u.p, v.p})) continue;
      const double len = (v.p - u.p).norm();
      adjacency_[i].emplace_back(j, len);
      adjacency_[j].emplace_back(i, len);
      ++edge_count_;
    }
  }
}

std::vector<VisibilityGraphPlanner::Link> VisibilityGraphPlanner::VisibleNodes(const Vec2& q) const {
  std::vector<Link> links;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!Tangent(nodes_[i], q) || !index_.SegmentInside({q, nodes_[i].p})) continue;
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
  if (index_.SegmentInside({from, to})) {
    result.status = PathStatus::kFound;
    result.waypoints = {from, to};
    result.length_m = (to - from).norm();
    return result;
  }
  const std::vector<Link> goal_links = VisibleNodes(to);
  if (goal_links.empty()) return result;
  std::vector<double> dist;
  std::vector<std::size_t> parent;
  Search(VisibleNodes(from), &to, goal_links, dist, parent);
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

std::vector<double> VisibilityGraphPlanner::PathLengths(const Vec2& from,
                                                        const std::vector<Vec2>& goals) const {
  std::vector<double> lengths(goals.size(), kInf);
  if (!index_.Contains(from)) return lengths;
  std::vector<double> dist;
  std::vector<std::size_t> parent;
  Search(VisibleNodes(from), nullptr, {}, dist, parent);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Vec2& goal = goals[g];
    if (!index_.Contains(goal)) continue;
    if (index_.SegmentInside({from, goal})) {
      lengths[g] = (goal - from).norm();
      continue;
    }
    for (const auto& [i, len] : VisibleNodes(goal)) lengths[g] = std::min(lengths[g], dist[i] + len);
  }
  return lengths;
}

}  // namespace fleetmap::planner
