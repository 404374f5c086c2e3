#include <gtest/gtest.h>

#include <string>

#include "shared/world/load_world.hpp"
#include "tests/unit/world/world_test_util.hpp"

namespace fleetmap::world {
namespace {

using testing::WorldPath;

TEST(YamlLoaderTest, TwoRoomsLoads) {
  const World world = LoadWorld(WorldPath("two_rooms.yaml"));
  EXPECT_EQ(world.name, "two_rooms");
  EXPECT_EQ(world.obstacles.size(), 7u);  // six walls and a column
  EXPECT_DOUBLE_EQ(world.bounds.min.x(), -1.0);
  EXPECT_DOUBLE_EQ(world.bounds.max.y(), 5.0);
  ASSERT_EQ(world.landmarks.size(), 4u);
  EXPECT_EQ(world.landmarks[1].class_name, "door");
  EXPECT_EQ(world.landmarks[2].class_name, "column");
  EXPECT_DOUBLE_EQ(world.landmarks[2].size_m, 0.3);
  EXPECT_EQ(world.landmarks[0].features.size(), 3u);
  ASSERT_EQ(world.start_poses.size(), 2u);
  EXPECT_DOUBLE_EQ(world.start_poses[1].x, 8.5);
  // A wall 10 m long, 0.2 m thick, with 0.1 m caps at both ends.
  EXPECT_NEAR(geometry::Area(world.obstacles[0]), 10.2 * 0.2, 1e-9);
  const geometry::Box2 wall = geometry::BoundingBox(world.obstacles[0].outer);
  EXPECT_NEAR(wall.min.x(), -0.1, 1e-9);
  EXPECT_NEAR(wall.max.y(), 0.1, 1e-9);
  for (const geometry::Polygon& p : world.obstacles)
    EXPECT_TRUE(geometry::IsCounterClockwise(p.outer));
}

TEST(YamlLoaderTest, BaseLoadsTheKthFloorFirst) {
  const World floor = LoadWorld(WorldPath("kth/50041193.world"));
  const World demo = LoadWorld(WorldPath("kth_demo.yaml"));
  EXPECT_EQ(demo.name, "kth_demo");
  EXPECT_EQ(demo.obstacles.size(), floor.obstacles.size() + 1);  // plus the column
  EXPECT_EQ(demo.landmarks.size(), 4u);
  EXPECT_EQ(demo.start_poses.size(), 3u);
  EXPECT_DOUBLE_EQ(demo.bounds.min.x(), floor.bounds.min.x());
  EXPECT_DOUBLE_EQ(demo.bounds.max.y(), floor.bounds.max.y());
}

TEST(YamlLoaderTest, DispatcherRecognisesMapServerYaml) {
  const World map = LoadWorld(WorldPath("maps/lse_arena/lse_arena.yaml"));
  EXPECT_FALSE(map.obstacles.empty());
  EXPECT_NEAR(map.bounds.Width(), 80 * 0.05, 1e-9);
}

TEST(YamlLoaderTest, BoundsDefaultToTheObstacles) {
  const std::string file = testing::OutputDir("yaml") + "/no_bounds.yml";
  testing::WriteFile(file, "walls:\n  - {from: [0, 0], to: [4, 0], thickness: 0.2}\n");
  const World world = LoadWorld(file);
  EXPECT_EQ(world.name, "no_bounds");
  EXPECT_NEAR(world.bounds.min.x(), -0.1, 1e-9);
  EXPECT_NEAR(world.bounds.max.x(), 4.1, 1e-9);
  EXPECT_NEAR(world.bounds.Height(), 0.2, 1e-9);
}

TEST(HouseExpoLoaderTest, OutlineBecomesTheHoleOfAGrownBox) {
  for (const char* name :
       {"houseexpo/house_expo_room_0000.json", "houseexpo/house_expo_room_1451.json"}) {
    SCOPED_TRACE(name);
    const World world = LoadWorld(WorldPath(name));
    ASSERT_EQ(world.obstacles.size(), 1u);
    EXPECT_GE(world.obstacles[0].holes.size(), 1u);
    testing::ExpectValidPolygons(world.obstacles);
    // bbox in the file: 0.1 .. 10.17 x 0.1 .. 8.16 (room 0000), grown by 1 m.
    EXPECT_NEAR(world.bounds.min.x(), 0.1 - 1.0, 0.02);
    const double box_area = world.bounds.Width() * world.bounds.Height();
    const double free_area = box_area - geometry::Area(world.obstacles);
    EXPECT_GT(free_area, 30.0);
    EXPECT_LT(free_area, (world.bounds.Width() - 2) * (world.bounds.Height() - 2));
  }
  const World small = LoadWorld(WorldPath("houseexpo/house_expo_room_0000.json"));
  EXPECT_NEAR(small.bounds.max.x(), 10.17 + 1.0, 1e-9);
  EXPECT_NEAR(small.bounds.max.y(), 8.16 + 1.0, 1e-9);
}

TEST(WorldTest, SegmentsListEveryRingEdge) {
  World world;
  world.obstacles.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}});
  world.obstacles.push_back({{{10, 0}, {11, 0}, {10, 1}}, {}});
  const std::vector<geometry::Segment> segments = world.Segments();
  ASSERT_EQ(segments.size(), 11u);
  EXPECT_EQ(segments[3].a, geometry::Vec2(0, 4));
  EXPECT_EQ(segments[3].b, geometry::Vec2(0, 0));
  EXPECT_EQ(segments[10].b, geometry::Vec2(10, 0));
}

}  // namespace
}  // namespace fleetmap::world
