#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "shared/world/load_world.hpp"
#include "tests/unit/world/world_test_util.hpp"

namespace fleetmap::world {
namespace {

using testing::ReadFile;
using testing::WorldPath;

std::vector<std::string> KthWorlds() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(WorldPath("kth")))
    if (entry.path().extension() == ".world") files.push_back(entry.path().string());
  return files;
}

std::size_t CountOccurrences(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos;
       pos = text.find(needle, pos + needle.size()))
    ++count;
  return count;
}

TEST(SdfLoaderTest, EveryKthFloorLoadsWithOneRectanglePerWall) {
  const std::vector<std::string> files = KthWorlds();
  ASSERT_EQ(files.size(), 16u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const World world = LoadWorld(file);
    const std::size_t walls = CountOccurrences(ReadFile(file), "<link name=\"Wall_");
    EXPECT_GE(walls, 62u);
    EXPECT_EQ(world.obstacles.size(), walls);
    for (const geometry::Polygon& p : world.obstacles) {
      EXPECT_EQ(p.outer.size(), 4u);
      EXPECT_TRUE(geometry::IsCounterClockwise(p.outer));
    }
    const geometry::Box2 box = geometry::BoundingBox(world.obstacles);
    EXPECT_DOUBLE_EQ(world.bounds.min.x(), box.min.x());
    EXPECT_DOUBLE_EQ(world.bounds.max.y(), box.max.y());
    EXPECT_GT(world.bounds.Width(), 20.0);
    EXPECT_LT(world.bounds.Width(), 300.0);
    EXPECT_EQ(world.Segments().size(), 4 * walls);
  }
}

TEST(SdfLoaderTest, KnownWallFootprintMatchesHandComposition) {
  // 50055647.world, Wall_0: box 1.15759305037 x 0.1, collision pose x 0.578796525187,
  // link pose (0.0244024885454, -20.1845438196, yaw pi/2), model pose (-10.9, 10.0845438196).
  // The collision offset turns into +y; the wall runs from the link origin upwards.
  const World world = LoadWorld(WorldPath("kth/50055647.world"));
  ASSERT_FALSE(world.obstacles.empty());
  const geometry::Box2 box = geometry::BoundingBox(world.obstacles[0].outer);
  const double x = 0.0244024885454 - 10.9;
  const double y = -20.1845438196 + 10.0845438196;
  EXPECT_NEAR(box.min.x(), x - 0.05, 1e-9);
  EXPECT_NEAR(box.max.x(), x + 0.05, 1e-9);
  EXPECT_NEAR(box.min.y(), y, 1e-9);
  EXPECT_NEAR(box.max.y(), y + 1.15759305037, 1e-9);
  EXPECT_NEAR(geometry::Area(world.obstacles[0]), 1.15759305037 * 0.1, 1e-9);
  EXPECT_EQ(world.name, "50055647");
}

TEST(SdfLoaderTest, ModelLinkAndCollisionPosesCompose) {
  const std::string file = testing::OutputDir("sdf") + "/posed.sdf";
  testing::WriteFile(file, R"(<sdf version="1.6"><world name="w">
    <model name="shifted"><pose>5 -3 0 0 0 1.5707963267948966</pose>
      <link name="a"><pose>1 0 0 0 0 0</pose>
        <collision name="c"><pose>0.5 0 1 0 0 0</pose>
          <geometry><box><size>1 0.2 2</size></box></geometry></collision>
        <collision name="ignored"><geometry><cylinder><radius>1</radius></cylinder></geometry>
        </collision>
      </link>
      <model name="inner"><pose>0 2 0 0 0 0</pose>
        <link name="b"><collision name="c"><geometry><box><size>0.4 0.4 1</size></box>
        </geometry></collision></link>
      </model>
    </model></world></sdf>)");
  const World world = LoadWorld(file);
  ASSERT_EQ(world.obstacles.size(), 2u);
  // Centre of the first box: model (5, -3) + R(90 deg) * (1 + 0.5, 0) = (5, -1.5).
  const geometry::Box2 a = geometry::BoundingBox(world.obstacles[0].outer);
  EXPECT_NEAR(0.5 * (a.min.x() + a.max.x()), 5.0, 1e-9);
  EXPECT_NEAR(0.5 * (a.min.y() + a.max.y()), -1.5, 1e-9);
  EXPECT_NEAR(a.Width(), 0.2, 1e-9);  // rotated: the 1 m side runs along y
  EXPECT_NEAR(a.Height(), 1.0, 1e-9);
  // Nested model: (5, -3) + R(90 deg) * (0, 2) = (3, -3).
  const geometry::Box2 b = geometry::BoundingBox(world.obstacles[1].outer);
  EXPECT_NEAR(0.5 * (b.min.x() + b.max.x()), 3.0, 1e-9);
  EXPECT_NEAR(0.5 * (b.min.y() + b.max.y()), -3.0, 1e-9);
}

}  // namespace
}  // namespace fleetmap::world
