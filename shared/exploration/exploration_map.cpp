#include "shared/exploration/exploration_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace fleetmap::exploration {

ExplorationMap::ExplorationMap(map::UnionMapOptions options, LandmarkMergeOptions merge)
    : union_(options), merge_(merge) {
  if (!(merge_.merge_radius_m >= 0.0))
    throw std::invalid_argument("ExplorationMap: merge_radius_m must be >= 0");
}

std::optional<std::size_t> ExplorationMap::FindLandmark(
    const messages::LandmarkObservation& seen) const {
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    const messages::MapLandmark& known = landmarks_[i];
    if (seen.landmark_id != 0 && known.landmark_id == seen.landmark_id) return i;
    if (seen.landmark_id == 0 && known.class_name == seen.class_name &&
        (known.position - seen.position).norm() <= merge_.merge_radius_m)
      return i;
  }
  return std::nullopt;
}

std::size_t ExplorationMap::Add(const messages::VisibilityRegion& region) {
  if (!region.region.outer.vertices.empty())
    union_.Add(region.region, region.robot_id, region.pose.pose.Translation());
  std::size_t known = 0;
  for (const messages::LandmarkObservation& seen : region.landmarks) {
    if (const auto i = FindLandmark(seen)) {
      ++known;
      // Running mean of the position; the best identification probability so far.
      messages::MapLandmark& l = landmarks_[*i];
      const double n = static_cast<double>(++landmark_counts_[*i]);
      l.position += (seen.position - l.position) / n;
      l.probability = std::max(l.probability, seen.probability);
      continue;
    }
    landmarks_.push_back({seen.landmark_id, seen.class_name, seen.probability, seen.position});
    landmark_counts_.push_back(1);
  }
  return known;
}

std::uint32_t ExplorationMap::AddMilestone(const geometry::Pose2& pose) {
  milestones_.push_back(pose);
  return static_cast<std::uint32_t>(milestones_.size() - 1);
}

void ExplorationMap::AddRoadmapEdge(std::uint32_t from, std::uint32_t to,
                                    std::vector<geometry::Vec2> path) {
  if (from >= milestones_.size() || to >= milestones_.size())
    throw std::invalid_argument("ExplorationMap: roadmap edge names an unknown milestone");
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  roadmap_.push_back({from, to, length, std::move(path)});
}

ExplorationMapState ExplorationMap::State() const {
  return {union_.State(), landmarks_, landmark_counts_, milestones_, roadmap_};
}

ExplorationMap ExplorationMap::FromState(map::UnionMapOptions options, LandmarkMergeOptions merge,
                                         const ExplorationMapState& state) {
  ExplorationMap out(options, merge);
  out.union_ = map::UnionMap::FromState(options, state.union_map);
  if (state.landmark_counts.size() != state.landmarks.size())
    throw std::invalid_argument("ExplorationMapState: landmarks and their counts differ in count");
  out.landmarks_ = state.landmarks;
  out.landmark_counts_ = state.landmark_counts;
  out.milestones_ = state.milestones;
  for (const RoadmapPath& e : state.roadmap)
    if (e.from >= out.milestones_.size() || e.to >= out.milestones_.size())
      throw std::invalid_argument("ExplorationMapState: a roadmap edge names an unknown milestone");
  out.roadmap_ = state.roadmap;
  return out;
}

std::vector<messages::RoadmapEdge> ExplorationMap::RoadmapEdges() const {
  std::vector<messages::RoadmapEdge> out;
  out.reserve(roadmap_.size());
  for (const RoadmapPath& e : roadmap_) out.push_back({e.from, e.to, e.length_m});
  return out;
}

}  // namespace fleetmap::exploration
