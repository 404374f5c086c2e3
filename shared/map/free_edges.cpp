// The FREE chains of the labelled union (paper: the free edges E_fr, section 4) and their
// stable ids across queries.
#include <map>

#include "shared/map/boundary.hpp"

namespace fleetmap::map {

geometry::Vec2 FreeEdge::Midpoint() const {
  if (chain.empty()) return {0.0, 0.0};
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) total += (chain[i + 1] - chain[i]).norm();
  double left = 0.5 * total;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const double len = (chain[i + 1] - chain[i]).norm();
    if (left <= len && len > 0.0) return chain[i] + (left / len) * (chain[i + 1] - chain[i]);
    left -= len;
  }
  return chain.back();
}

namespace detail {

std::uint32_t MajorityRobot(const std::map<std::uint32_t, double>& length_by_robot) {
  std::uint32_t best = 0;
  double best_len = -1.0;
  for (const auto& [robot, len] : length_by_robot)
    if (len > best_len) {
      best = robot;
      best_len = len;
    }
  return best;
}

namespace {

using geometry::EdgeKind;

void AddChains(const TaggedRing& ring, double min_length_m, Chains& out) {
  const std::size_t n = ring.vertices.size();
  if (n < 2) return;
  // Start at an edge whose predecessor is FULL, so no chain wraps past the start; an all-FREE
  // ring gives one closed chain from vertex 0.
  std::size_t start = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (ring.kinds[(i + n - 1) % n] == EdgeKind::kFull) {
      start = i;
      break;
    }
  FreeEdge current;
  std::map<std::uint32_t, double> by_robot;
  const auto finish = [&]() {
    if (current.chain.size() >= 2) {
      current.robot_id = MajorityRobot(by_robot);
      (current.length_m >= min_length_m ? out.long_edges : out.short_edges).push_back(current);
    }
    current = FreeEdge{};
    by_robot.clear();
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    if (ring.kinds[i] != EdgeKind::kFree) {
      finish();
      continue;
    }
    const geometry::Vec2& a = ring.vertices[i];
    const geometry::Vec2& b = ring.vertices[(i + 1) % n];
    if (current.chain.empty()) current.chain.push_back(a);
    current.chain.push_back(b);
    current.length_m += (b - a).norm();
    by_robot[ring.robots[i]] += (b - a).norm();
  }
  finish();
}

}  // namespace

Chains ExtractFreeChains(const std::vector<TaggedPolygon>& polygons, double min_length_m) {
  Chains out;
  for (const TaggedPolygon& p : polygons) {
    AddChains(p.outer, min_length_m, out);
    for (const TaggedRing& h : p.holes) AddChains(h, min_length_m, out);
  }
  return out;
}

void AssignIds(std::vector<FreeEdge>& chains, const std::vector<FreeEdge>& previous,
               double tolerance_m, std::uint64_t& next_id) {
  std::vector<bool> taken(previous.size(), false);
  for (FreeEdge& chain : chains) {
    chain.id = 0;
    for (std::size_t j = 0; j < previous.size() && chain.id == 0; ++j) {
      const FreeEdge& old = previous[j];
      if (taken[j] || old.chain.empty()) continue;
      if ((old.chain.front() - chain.chain.front()).norm() <= tolerance_m &&
          (old.chain.back() - chain.chain.back()).norm() <= tolerance_m) {
        chain.id = old.id;
        taken[j] = true;
      }
    }
    if (chain.id == 0) chain.id = next_id++;
  }
}

}  // namespace detail
}  // namespace fleetmap::map
