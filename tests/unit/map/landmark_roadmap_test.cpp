// LandmarkMap merging (paper 3.1) and the Roadmap's Dijkstra back-tracking (paper 4-5).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shared/map/landmark_map.hpp"
#include "shared/map/map_update.hpp"
#include "shared/map/roadmap.hpp"

namespace fleetmap::map {
namespace {

messages::LandmarkObservation Obs(const char* cls, double x, double y, double p) {
  messages::LandmarkObservation o;
  o.class_name = cls;
  o.position = {x, y};
  o.probability = p;
  return o;
}

TEST(LandmarkMapTest, MergesByClassAndPositionKeepingMaxProbabilityAndMeanPosition) {
  LandmarkMap lm;
  const auto a = lm.Add(Obs("poster", 1.0, 1.0, 0.6));
  EXPECT_EQ(lm.Add(Obs("poster", 1.2, 1.0, 0.9)), a);
  EXPECT_EQ(lm.Add(Obs("poster", 1.1, 1.3, 0.5)), a);
  const auto door = lm.Add(Obs("door", 1.1, 1.1, 0.7));  // other class, same place
  const auto far = lm.Add(Obs("poster", 3.0, 1.0, 0.8));  // same class, beyond the radius
  EXPECT_NE(door, a);
  EXPECT_NE(far, a);
  ASSERT_EQ(lm.Landmarks().size(), 3u);
  const Landmark& l = lm.Landmarks()[0];
  EXPECT_EQ(l.observations, 3u);
  EXPECT_DOUBLE_EQ(l.probability, 0.9);
  EXPECT_NEAR(l.position.x(), 1.1, 1e-12);
  EXPECT_NEAR(l.position.y(), 1.1, 1e-12);
  geometry::Polygon box{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}};
  EXPECT_EQ(lm.Within(box).size(), 2u);
  EXPECT_EQ(lm.ToMessages().size(), 3u);
}

TEST(LandmarkMapTest, BadObservationsThrow) {
  LandmarkMap lm;
  EXPECT_THROW(lm.Add(Obs("", 0, 0, 0.5)), std::invalid_argument);
  EXPECT_THROW(lm.Add(Obs("poster", std::nan(""), 0, 0.5)), std::invalid_argument);
  EXPECT_THROW(lm.Add(Obs("poster", 0, 0, 1.5)), std::invalid_argument);
  EXPECT_THROW(lm.Add(Obs("poster", 0, 0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(LandmarkMap({-1.0}), std::invalid_argument);
  EXPECT_TRUE(lm.Landmarks().empty());
}

TEST(RoadmapTest, ShortestPathBacktracksAlongTravelledPaths) {
  Roadmap rm;
  const auto a = rm.AddMilestone({0, 0, 0}, 1);
  const auto b = rm.AddMilestone({2, 0, 0}, 1);
  const auto c = rm.AddMilestone({2, 2, 0}, 1);
  const auto d = rm.AddMilestone({0, 2, 0}, 2);
  rm.Connect(a, b);
  rm.Connect(b, c);
  rm.Connect(a, d, {{0, 0}, {-1, 1}, {0, 2}});  // a detour: 2 sqrt 2
  rm.Connect(d, c);
  const RoadmapPath p = rm.ShortestPath(c, a);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, 4.0, 1e-12);
  EXPECT_EQ(p.milestones, (std::vector<std::uint32_t>{c, b, a}));
  ASSERT_EQ(p.waypoints.size(), 3u);
  const RoadmapPath q = rm.ShortestPath(d, b);
  ASSERT_TRUE(q.found);
  EXPECT_NEAR(q.length_m, 4.0, 1e-12);  // d-c-b (4) beats d-a-b (2 sqrt 2 + 2)
  EXPECT_EQ(rm.Nearest({1.9, 2.2}), c);
  const auto e = rm.AddMilestone({9, 9, 0}, 1);
  EXPECT_FALSE(rm.ShortestPath(a, e).found);
  EXPECT_TRUE(rm.ShortestPath(a, a).found);
  EXPECT_EQ(rm.ToMessages().size(), 4u);
  EXPECT_EQ(rm.MilestonePoses().size(), 5u);
}

TEST(RoadmapTest, BadInputThrows) {
  Roadmap rm;
  EXPECT_FALSE(rm.Nearest({0, 0}).has_value());
  EXPECT_THROW(rm.AddMilestone({std::nan(""), 0, 0}, 1), std::invalid_argument);
  const auto a = rm.AddMilestone({0, 0, 0}, 1);
  const auto b = rm.AddMilestone({1, 0, 0}, 1);
  EXPECT_THROW(rm.Connect(a, 7), std::invalid_argument);
  EXPECT_THROW(rm.Connect(a, b, {{0, 0}, {5, 5}}), std::invalid_argument);
  EXPECT_THROW(rm.ShortestPath(a, 9), std::invalid_argument);
}

TEST(MapUpdateTest, CarriesPolygonsLandmarksAndRoadmap) {
  UnionMap um;
  geometry::LabelledPolygon sq;
  sq.outer.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  sq.outer.kinds.assign(4, geometry::EdgeKind::kFull);
  um.Add(sq, 4);
  LandmarkMap lm;
  lm.Add(Obs("column", 0.5, 0.5, 0.8));
  Roadmap rm;
  rm.Connect(rm.AddMilestone({0.5, 0.5, 0}, 4), rm.AddMilestone({0.6, 0.5, 0}, 4));
  const auto u = BuildMapUpdate(um, lm, rm, 3, 1.5);
  EXPECT_EQ(u.version, 3u);
  ASSERT_EQ(u.polygons.size(), 1u);
  EXPECT_EQ(u.polygons[0].robot_id, 4u);
  EXPECT_EQ(u.landmarks.size(), 1u);
  EXPECT_EQ(u.milestones.size(), 2u);
  ASSERT_EQ(u.roadmap.size(), 1u);
  EXPECT_NEAR(u.roadmap[0].length_m, 0.1, 1e-12);
}

}  // namespace
}  // namespace fleetmap::map
