#include "shared/map/roadmap.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace fleetmap::map {

namespace {

double PathLength(const std::vector<geometry::Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) len += (path[i + 1] - path[i]).norm();
  return len;
}

}  // namespace

std::uint32_t Roadmap::AddMilestone(const geometry::Pose2& pose, std::uint32_t robot_id) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    throw std::invalid_argument("Roadmap::AddMilestone: non-finite pose");
  const auto id = static_cast<std::uint32_t>(milestones_.size());
  milestones_.push_back({id, pose, robot_id});
  adjacency_.emplace_back();
  return id;
}

void Roadmap::Connect(std::uint32_t from, std::uint32_t to, std::vector<geometry::Vec2> path) {
  if (from >= milestones_.size() || to >= milestones_.size())
    throw std::invalid_argument("Roadmap::Connect: unknown milestone " +
                                std::to_string(std::max(from, to)));
  const geometry::Vec2 a = milestones_[from].pose.Translation();
  const geometry::Vec2 b = milestones_[to].pose.Translation();
  if (path.empty()) path = {a, b};
  for (const geometry::Vec2& p : path)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw std::invalid_argument("Roadmap::Connect: non-finite waypoint");
  if (path.size() < 2 || (path.front() - a).norm() > 1e-3 || (path.back() - b).norm() > 1e-3)
    throw std::invalid_argument("Roadmap::Connect: path does not join the two milestones");
  const double length = PathLength(path);
  links_.push_back({from, to, std::move(path), length});
  adjacency_[from].push_back(links_.size() - 1);
  adjacency_[to].push_back(links_.size() - 1);
}

std::optional<std::uint32_t> Roadmap::Nearest(const geometry::Vec2& p) const {
  std::optional<std::uint32_t> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Milestone& m : milestones_) {
    const double d = (m.pose.Translation() - p).norm();
    if (d < best_d) {
      best_d = d;
      best = m.id;
    }
  }
  return best;
}

RoadmapPath Roadmap::ShortestPath(std::uint32_t from, std::uint32_t to) const {
  if (from >= milestones_.size() || to >= milestones_.size())
    throw std::invalid_argument("Roadmap::ShortestPath: unknown milestone");
  const std::size_t n = milestones_.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> via(n, links_.size());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[from] = 0.0;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u] || u == to) continue;
    for (std::size_t l : adjacency_[u]) {
      const std::uint32_t v = links_[l].from == u ? links_[l].to : links_[l].from;
      if (d + links_[l].length_m < dist[v]) {
        dist[v] = d + links_[l].length_m;
        via[v] = l;
        open.push({dist[v], v});
      }
    }
  }
  RoadmapPath out;
  if (!std::isfinite(dist[to])) return out;
  out.found = true;
  out.length_m = dist[to];
  std::vector<std::size_t> chain;
  for (std::uint32_t v = to; v != from;) {
    chain.push_back(via[v]);
    v = links_[via[v]].from == v ? links_[via[v]].to : links_[via[v]].from;
  }
  std::uint32_t at = from;
  out.milestones.push_back(from);
  out.waypoints.push_back(milestones_[from].pose.Translation());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const RoadmapLink& link = links_[*it];
    std::vector<geometry::Vec2> pts = link.path;
    if (link.from != at) std::reverse(pts.begin(), pts.end());
    out.waypoints.insert(out.waypoints.end(), pts.begin() + 1, pts.end());
    at = link.from == at ? link.to : link.from;
    out.milestones.push_back(at);
  }
  return out;
}

std::vector<geometry::Pose2> Roadmap::MilestonePoses() const {
  std::vector<geometry::Pose2> out;
  for (const Milestone& m : milestones_) out.push_back(m.pose);
  return out;
}

std::vector<messages::RoadmapEdge> Roadmap::ToMessages() const {
  std::vector<messages::RoadmapEdge> out;
  for (const RoadmapLink& l : links_) out.push_back({l.from, l.to, l.length_m});
  return out;
}

}  // namespace fleetmap::map
