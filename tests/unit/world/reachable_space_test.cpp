#include "shared/world/reachable_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "shared/geometry/segment.hpp"
#include "shared/world/load_world.hpp"
#include "tests/unit/world/world_test_util.hpp"

namespace fleetmap::world {
namespace {

using testing::WorldPath;

// Area a disc of radius r cannot reach in one 90-degree corner of free space.
double CornerLoss(double r) {
  return r * r * (1.0 - std::numbers::pi / 4.0);
}

TEST(ReachableSpaceTest, TwoRoomsMatchesHandComputation) {
  const World world = LoadWorld(WorldPath("two_rooms.yaml"));
  const double r = 0.2;
  // Inside the walls: 9.8 x 3.8, minus the two door-wall stubs (0.2 x 1.5 each) and the
  // 0.3 m column; the disc misses the 8 corners of the two rooms.
  const double expected = 9.8 * 3.8 - 2 * 0.2 * 1.5 - 0.09 - 8 * CornerLoss(r);
  const geometry::MultiPolygon reachable = ReachableFreeSpace(world, world.start_poses, r);
  EXPECT_NEAR(geometry::Area(reachable), expected, 0.02 * expected);
  testing::ExpectValidPolygons(reachable);
  // The ring between the outer walls and the bounds is free but not reachable.
  const double free_area = geometry::Area(FreeSpace(world));
  EXPECT_GT(free_area, expected + 10.0);
  EXPECT_FALSE(geometry::Contains(reachable, geometry::Vec2(-0.5, -0.5)));
  EXPECT_FALSE(geometry::Contains(reachable, geometry::Vec2(7.5, 2.0)));  // the column
}

TEST(ReachableSpaceTest, StartInClosedRoomGivesOnlyThatRoom) {
  World world = LoadWorld(WorldPath("two_rooms.yaml"));
  world.obstacles.push_back({{{4.9, 1.4}, {5.1, 1.4}, {5.1, 2.6}, {4.9, 2.6}}, {}});  // door shut
  const double r = 0.2;
  const geometry::MultiPolygon left = ReachableFreeSpace(world, {{1.5, 2.0, 0.0}}, r);
  EXPECT_NEAR(geometry::Area(left), 4.8 * 3.8 - 4 * CornerLoss(r), 0.02 * 18.24);
  EXPECT_FALSE(geometry::Contains(left, geometry::Vec2(8.0, 2.0)));
  // Both starts: both rooms.
  const geometry::MultiPolygon both = ReachableFreeSpace(world, world.start_poses, r);
  EXPECT_EQ(both.size(), 2u);
  EXPECT_NEAR(geometry::Area(both), 2 * 4.8 * 3.8 - 0.09 - 8 * CornerLoss(r), 0.02 * 36.0);
}

TEST(ReachableSpaceTest, NarrowDoorBlocksALargeRobot) {
  const World world = LoadWorld(WorldPath("two_rooms.yaml"));
  // The door is 0.8 m wide: a robot of radius 0.45 m cannot pass.
  const geometry::MultiPolygon reachable = ReachableFreeSpace(world, {{1.5, 2.0, 0.0}}, 0.45);
  EXPECT_LT(geometry::Area(reachable), 4.8 * 3.8);
  EXPECT_GT(geometry::Area(reachable), 0.9 * 4.8 * 3.8 - 1.0);
}

TEST(ReachableSpaceTest, StartTooCloseToAWallReachesNothing) {
  const World world = LoadWorld(WorldPath("two_rooms.yaml"));
  EXPECT_TRUE(ReachableFreeSpace(world, {{0.15, 2.0, 0.0}}, 0.2).empty());
  EXPECT_TRUE(ReachableFreeSpace(world, {}, 0.2).empty());
}

TEST(ReachableSpaceTest, BadArgumentsThrow) {
  const World world = LoadWorld(WorldPath("two_rooms.yaml"));
  EXPECT_THROW(ReachableFreeSpace(world, world.start_poses, -0.1), std::invalid_argument);
  EXPECT_THROW(ReachableFreeSpace(world, world.start_poses, std::nan("")), std::invalid_argument);
  EXPECT_THROW(ReachableFreeSpace(World{}, world.start_poses, 0.2), std::invalid_argument);
  EXPECT_THROW(PickStartPoses(world, 2, 0.2, 1, -1.0), std::invalid_argument);
}

// Clearance of p from every wall edge.
double Clearance(const World& world, const geometry::Vec2& p) {
  double best = 1e9;
  for (const geometry::Segment& s : world.Segments())
    best = std::min(best, geometry::DistanceToSegment(p, s));
  return best;
}

TEST(PickStartPosesTest, KthFloorGivesValidSeparatedDeterministicPoses) {
  const World world = LoadWorld(WorldPath("kth/50045228.world"));
  const double r = 0.25;
  const std::vector<geometry::Pose2> poses = PickStartPoses(world, 5, r, 42, 2.0);
  ASSERT_EQ(poses.size(), 5u);
  const geometry::MultiPolygon free = FreeSpace(world);
  const geometry::MultiPolygon reachable = ReachableFreeSpace(world, {poses[0]}, r);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(geometry::Contains(free, poses[i].Translation()));
    EXPECT_GE(Clearance(world, poses[i].Translation()), r + kStartClearanceMarginM - 1e-3);
    EXPECT_TRUE(geometry::Contains(reachable, poses[i].Translation()));  // one component
    EXPECT_LE(std::abs(poses[i].theta), std::numbers::pi);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((poses[i].Translation() - poses[j].Translation()).norm(), 2.0);
  }
  const std::vector<geometry::Pose2> again = PickStartPoses(world, 5, r, 42, 2.0);
  const std::vector<geometry::Pose2> other = PickStartPoses(world, 5, r, 43, 2.0);
  ASSERT_EQ(again.size(), 5u);
  EXPECT_EQ(again[3].x, poses[3].x);
  EXPECT_EQ(again[3].theta, poses[3].theta);
  EXPECT_NE(other[0].x, poses[0].x);
}

TEST(PickStartPosesTest, ReturnsFewerOnlyWhenTheRoomIsFull) {
  World world;
  world.bounds = geometry::Box2{{0, 0}, {2, 2}};
  // 2 x 2 m free box, radius 0.2 + 0.05 margin: the region is 1.5 x 1.5 m; poses 3 m apart fit
  // only once.
  EXPECT_EQ(PickStartPoses(world, 4, 0.2, 7, 3.0).size(), 1u);
  EXPECT_EQ(PickStartPoses(world, 4, 0.2, 7, 0.3).size(), 4u);
  EXPECT_TRUE(PickStartPoses(world, 4, 1.5, 7).empty());
  EXPECT_TRUE(PickStartPoses(world, 0, 0.2, 7).empty());
}

TEST(PickStartPosesTest, PrefersTheInsideOverTheYard) {
  // With wide bounds, the free yard between the outer walls and the bounds is far larger
  // than the rooms, but it reaches the border of the bounds, so the rooms are chosen.
  World world = LoadWorld(WorldPath("two_rooms.yaml"));
  world.bounds = geometry::Box2{{-5, -5}, {15, 9}};
  const geometry::Polygon region = StartRegion(world, 0.2);
  EXPECT_LT(geometry::Area(region), 36.0);
  EXPECT_TRUE(geometry::Contains(region, geometry::Vec2(2.0, 2.0)));
  for (const geometry::Pose2& p : PickStartPoses(world, 6, 0.2, 3, 0.5)) {
    EXPECT_GT(p.x, 0.1);
    EXPECT_LT(p.x, 9.9);
    EXPECT_GT(p.y, 0.1);
    EXPECT_LT(p.y, 3.9);
  }
}

TEST(ReachableSpaceTest, KthDemoStartsLieInOneReachableComponent) {
  const World world = LoadWorld(WorldPath("kth_demo.yaml"));
  const double r = 0.3;
  const geometry::MultiPolygon reachable = ReachableFreeSpace(world, {world.start_poses[0]}, r);
  for (const geometry::Pose2& s : world.start_poses)
    EXPECT_TRUE(geometry::Contains(reachable, s.Translation()));
  for (const WorldLandmark& l : world.landmarks) EXPECT_EQ(l.features.size(), 3u);
}

}  // namespace
}  // namespace fleetmap::world
