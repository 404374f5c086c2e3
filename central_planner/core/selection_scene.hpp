#pragma once
// The plain inputs of SELECT_NEW_POS(U_f, R, M) (paper section 3): the map M as the union
// map exposes it (explored region, labelled boundary, free edges U_f, full edges, known
// landmarks), the safe region C_r- with its path planner (paper section 4), the robot R
// (pose, cumulative uncertainty Gamma) and its sensor (maximum range, field of view). Kept
// free of the UnionMap class so that unit tests build scenes by hand.
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "shared/common/rng.hpp"
#include "shared/geometry/labelled_polygon.hpp"
#include "shared/map/union_map.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::planner {

// The sensor as the planner models it (paper section 5, question 3: max distance sensed,
// viewing frustum). fov_rad = 2 pi is omnidirectional; a limited field of view is centred on
// the robot's heading.
struct SensorModel {
  double max_range_m = 8.0;
  double fov_rad = 2.0 * std::numbers::pi;
  bool IsOmnidirectional() const { return fov_rad >= 2.0 * std::numbers::pi - 1e-9; }
};

// Throws std::invalid_argument unless 0 < max_range_m < inf and 0 < fov_rad <= 2 pi.
inline void Validate(const SensorModel& sensor) {
  if (!(sensor.max_range_m > 0.0 && sensor.max_range_m < 1e9)) {
    throw std::invalid_argument("sensor: max_range_m must be in (0, 1e9)");
  }
  if (!(sensor.fov_rad > 0.0 && sensor.fov_rad <= 2.0 * std::numbers::pi + 1e-9)) {
    throw std::invalid_argument("sensor: fov_rad must be in (0, 2 pi]");
  }
}

// A view of the map and the safe region for one decision. Every member refers to storage the
// caller keeps alive for the call (UnionMap::FullEdges() returns by value: keep the vector).
// From a map::UnionMap: {map.Explored(), map.Labelled(), map.FreeEdges(), full_edges,
// landmarks, safe_region, *planner}.
struct SelectionScene {
  const geometry::MultiPolygon& explored;
  const std::vector<geometry::LabelledPolygon>& labelled;
  const std::vector<map::FreeEdge>& free_edges;
  const std::vector<geometry::Segment>& full_edges;
  const std::vector<messages::MapLandmark>& landmarks;
  const geometry::MultiPolygon& safe_region;
  const PathPlanner& planner;
};

// The robot R that is to move: its pose estimate and cumulative uncertainty Gamma.
struct RobotContext {
  geometry::Pose2 pose;
  double gamma = 0.0;
  std::uint32_t robot_id = 0;
};

// A uniform double in [0, 1) from the top 53 bits of one draw: the same numbers on every
// standard library (std::uniform_real_distribution is implementation-defined).
inline double Uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace fleetmap::planner
