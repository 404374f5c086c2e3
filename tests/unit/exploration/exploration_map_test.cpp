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

// A far view claims free space over a thin wall at x = 5; a close view from (3.5, 2) sees the
// wall's face. The region's pose is the viewpoint of the union's carving (UnionMapOptions).
messages::VisibilityRegion Region(geometry::LabelledPolygon polygon, geometry::Pose2 pose) {
  messages::VisibilityRegion r;
  r.robot_id = 1;
  r.pose.pose = pose;
  r.region = std::move(polygon);
  return r;
}

geometry::LabelledPolygon Rect(double x0, double x1, geometry::EdgeKind right) {
  using geometry::EdgeKind;
  geometry::LabelledPolygon p;
  p.outer.vertices = {{x0, 0.0}, {x1, 0.0}, {x1, 4.0}, {x0, 4.0}};
  p.outer.kinds = {EdgeKind::kFree, right, EdgeKind::kFree, EdgeKind::kFree};
  return p;
}

// The far view, then the close view taken from `x` on the line y = 2.
ExplorationMap FarThenCloseFrom(double x) {
  ExplorationMap map;
  map.Add(Region(Rect(0.0, 10.0, geometry::EdgeKind::kFree), {1.0, 2.0, 0.0}));
  map.Add(Region(Rect(0.0, 5.0, geometry::EdgeKind::kFull), {x, 2.0, 0.0}));
  return map;
}

TEST(ExplorationMap, AWallSeenFromTheRegionsPoseIsCutOutOfTheFreeSpace) {
  const ExplorationMap near = FarThenCloseFrom(3.5);  // 2.5 m from the wall's ends
  EXPECT_LT(near.union_map().ExploredArea(), 40.0 - 0.1);
  EXPECT_EQ(near.union_map().Explored().size(), 2u);
  const ExplorationMap far = FarThenCloseFrom(0.5);  // 5.4 m: beyond carve_range_m
  EXPECT_NEAR(far.union_map().ExploredArea(), 40.0, 1e-9);
}

}  // namespace
}  // namespace fleetmap::exploration
