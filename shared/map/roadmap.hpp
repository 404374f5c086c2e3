#pragma once
// The roadmap of the map (paper sections 4-5): milestones are the positions where a robot
// sensed, links are the admissible paths it travelled between them. A robot that has no free
// edge left near it goes back along the roadmap to a remembered free edge: ShortestPath is
// Dijkstra over the links, returning the travelled waypoints.
#include <cstdint>
#include <optional>
#include <vector>

#include "shared/geometry/pose.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::map {

struct Milestone {
  std::uint32_t id = 0;  // index in Milestones()
  geometry::Pose2 pose;  // the sensing pose
  std::uint32_t robot_id = 0;
};

struct RoadmapLink {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::vector<geometry::Vec2> path;  // from's position ... to's position
  double length_m = 0.0;             // along the path
};

// A walk along the roadmap; found is false when the milestones are not connected.
struct RoadmapPath {
  bool found = false;
  std::vector<std::uint32_t> milestones;  // from ... to
  std::vector<geometry::Vec2> waypoints;  // the links' paths joined
  double length_m = 0.0;
};

class Roadmap {
 public:
  // Adds a sensing pose and returns its id. Throws std::invalid_argument on a non-finite pose.
  std::uint32_t AddMilestone(const geometry::Pose2& pose, std::uint32_t robot_id);
  // Records the path travelled between two milestones (both ways). An empty path means the
  // straight segment; otherwise it must start at `from` and end at `to` (within 1 mm). Throws
  // std::invalid_argument on unknown ids or a path that does not join them.
  void Connect(std::uint32_t from, std::uint32_t to, std::vector<geometry::Vec2> path = {});
  // The milestone nearest to p, none when the roadmap is empty.
  std::optional<std::uint32_t> Nearest(const geometry::Vec2& p) const;
  // Dijkstra over the links. Throws std::invalid_argument on unknown ids.
  RoadmapPath ShortestPath(std::uint32_t from, std::uint32_t to) const;

  const std::vector<Milestone>& Milestones() const { return milestones_; }
  const std::vector<RoadmapLink>& Links() const { return links_; }
  // Messages form (MapUpdate.milestones and .roadmap).
  std::vector<geometry::Pose2> MilestonePoses() const;
  std::vector<messages::RoadmapEdge> ToMessages() const;

 private:
  std::vector<Milestone> milestones_;
  std::vector<RoadmapLink> links_;
  std::vector<std::vector<std::size_t>> adjacency_;  // per milestone: indices into links_
};

}  // namespace fleetmap::map
