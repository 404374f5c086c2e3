#pragma once
// The matching model of paper section 3.3: "the previously explored region", kept by the agent
// as the world-frame laser end points of its last few accepted perceptions. The new scan is
// aligned against these points by the partial Hausdorff distance.
#include <cstddef>
#include <deque>
#include <vector>

#include "shared/geometry/pose.hpp"

namespace fleetmap::agent {

class LocalPointModel {
 public:
  // Keeps the points of at most `max_scans` perceptions (>= 1).
  explicit LocalPointModel(std::size_t max_scans);

  // Adds one perception: its end points in the robot frame, placed by `pose`.
  void Add(const std::vector<geometry::Vec2>& robot_frame_points, const geometry::Pose2& pose);
  // Every kept point (world frame), oldest perception first.
  std::vector<geometry::Vec2> Points() const;
  bool Empty() const { return scans_.empty(); }
  void Clear() { scans_.clear(); }

 private:
  std::size_t max_scans_;
  std::deque<std::vector<geometry::Vec2>> scans_;
};

}  // namespace fleetmap::agent
