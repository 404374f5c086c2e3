// The map M of the exploration: landmarks merged by identity or class and position, and the
// roadmap of milestones and travelled paths (paper section 5).
#include <gtest/gtest.h>

#include <stdexcept>

#include "shared/exploration/exploration_map.hpp"

namespace fleetmap::exploration {
namespace {

messages::VisibilityRegion Seen(std::uint32_t id, const std::string& cls, geometry::Vec2 at,
                                double p) {
  messages::VisibilityRegion r;
  messages::LandmarkObservation o;
  o.landmark_id = id;
  o.class_name = cls;
  o.position = at;
  o.probability = p;
  r.landmarks.push_back(o);
  return r;
}

TEST(ExplorationMap, MergesLandmarksByIdOrByClassAndPosition) {
  ExplorationMap map;
  EXPECT_EQ(map.Add(Seen(7, "poster", {1.0, 1.0}, 0.8)), 0u);
  EXPECT_EQ(map.Add(Seen(7, "poster", {1.2, 1.0}, 0.9)), 1u);  // same id: re-recognised
  ASSERT_EQ(map.landmarks().size(), 1u);
  EXPECT_NEAR(map.landmarks()[0].position.x(), 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(map.landmarks()[0].probability, 0.9);
  EXPECT_EQ(map.Add(Seen(0, "door", {5.0, 0.0}, 0.85)), 0u);
  EXPECT_EQ(map.Add(Seen(0, "door", {5.3, 0.0}, 0.85)), 1u);    // within 0.5 m
  EXPECT_EQ(map.Add(Seen(0, "door", {7.0, 0.0}, 0.85)), 0u);    // too far: a new one
  EXPECT_EQ(map.Add(Seen(0, "column", {5.0, 0.0}, 0.85)), 0u);  // other class
  EXPECT_EQ(map.landmarks().size(), 4u);
}

TEST(ExplorationMap, RoadmapEdgesJoinMilestonesWithTheirPathLength) {
  ExplorationMap map;
  const auto a = map.AddMilestone({0.0, 0.0, 0.0});
  const auto b = map.AddMilestone({3.0, 4.0, 0.0});
  map.AddRoadmapEdge(a, b, {{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}});
  ASSERT_EQ(map.roadmap().size(), 1u);
  EXPECT_DOUBLE_EQ(map.roadmap()[0].length_m, 7.0);
  EXPECT_EQ(map.RoadmapEdges()[0].to, b);
  EXPECT_THROW(map.AddRoadmapEdge(a, 5, {}), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::exploration
