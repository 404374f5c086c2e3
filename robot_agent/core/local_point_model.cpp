#include "robot_agent/core/local_point_model.hpp"

#include <stdexcept>

namespace fleetmap::agent {

LocalPointModel::LocalPointModel(std::size_t max_scans) : max_scans_(max_scans) {
  if (max_scans_ == 0) throw std::invalid_argument("LocalPointModel: max_scans must be >= 1");
}

void LocalPointModel::Add(const std::vector<geometry::Vec2>& robot_frame_points,
                          const geometry::Pose2& pose) {
  std::vector<geometry::Vec2> world;
  world.reserve(robot_frame_points.size());
  for (const auto& p : robot_frame_points) world.push_back(pose.Transform(p));
  scans_.push_back(std::move(world));
  while (scans_.size() > max_scans_) scans_.pop_front();
}

std::vector<geometry::Vec2> LocalPointModel::Points() const {
  std::vector<geometry::Vec2> out;
  for (const auto& scan : scans_) out.insert(out.end(), scan.begin(), scan.end());
  return out;
}

}  // namespace fleetmap::agent
