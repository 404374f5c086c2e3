#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "shared/world/load_world.hpp"
#include "tests/unit/world/world_test_util.hpp"

namespace fleetmap::world {
namespace {

using testing::OutputDir;
using testing::WorldPath;
using testing::WriteFile;

// Occupied-or-unknown pixels of an 8-bit P5 file, counted without the loader's code:
// occupancy p = (255 - v) / 255 and a pixel counts unless p < free_thresh.
std::size_t CountBlockedPixels(const std::string& pgm, double free_thresh) {
  std::istringstream in(testing::ReadFile(pgm));
  std::string magic;
  in >> magic;
  int values[3];
  for (int& v : values) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      in >> std::ws;
    }
    in >> v;
  }
  in.get();
  std::size_t blocked = 0;
  for (int i = 0; i < values[0] * values[1]; ++i) {
    const int v = static_cast<unsigned char>(in.get());
    blocked += !((255.0 - v) / 255.0 < free_thresh);
  }
  return blocked;
}

void ExpectAreaMatchesPixels(const std::string& yaml, const std::string& pgm, double res) {
  const World world = LoadWorld(WorldPath(yaml));
  const double pixel_area = CountBlockedPixels(WorldPath(pgm), 0.196) * res * res;
  EXPECT_GT(pixel_area, 0.5);
  EXPECT_NEAR(geometry::Area(world.obstacles), pixel_area, 0.03 * pixel_area);
  testing::ExpectValidPolygons(world.obstacles);
}

TEST(MapLoaderTest, WillowObstacleAreaMatchesOccupiedPixels) {
  ExpectAreaMatchesPixels("maps/willow/willow-full-0.05.yaml", "maps/willow/willow-full-0.05.pgm",
                          0.05);
  const World world = LoadWorld(WorldPath("maps/willow/willow-full-0.05.yaml"));
  EXPECT_NEAR(world.bounds.Width(), 1165 * 0.05, 1e-9);
  EXPECT_NEAR(world.bounds.Height(), 945 * 0.05, 1e-9);
  EXPECT_EQ(world.name, "willow-full-0.05");
}

TEST(MapLoaderTest, LseArenaObstacleAreaMatchesOccupiedPixels) {
  ExpectAreaMatchesPixels("maps/lse_arena/lse_arena.yaml", "maps/lse_arena/lse_arena.pgm", 0.05);
}

// A 4 x 3 map whose only occupied pixel is the top-left one; row 0 is the top (largest y).
TEST(MapLoaderTest, RowZeroIsTheTopAndOriginShifts) {
  const std::string dir = OutputDir("map_small");
  WriteFile(dir + "/plain.pgm",
            "P2\n# plain greymap\n4 3\n# maxval next\n255\n0 254 254 254\n254 254 254 254\n"
            "254 254 254 254\n");
  WriteFile(dir + "/plain.yaml",
            "image: plain.pgm\nresolution: 0.5\norigin: [10.0, -2.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const World world = LoadWorld(dir + "/plain.yaml");
  ASSERT_EQ(world.obstacles.size(), 1u);
  EXPECT_NEAR(geometry::Area(world.obstacles), 0.25, 1e-9);
  const geometry::Box2 box = geometry::BoundingBox(world.obstacles);
  EXPECT_NEAR(box.min.x(), 10.0, 1e-9);
  EXPECT_NEAR(box.max.y(), -2.0 + 1.5, 1e-9);
  EXPECT_NEAR(box.min.y(), -2.0 + 1.0, 1e-9);
  EXPECT_NEAR(world.bounds.max.x(), 12.0, 1e-9);
}

// Binary P5 with negate: bright pixels are occupied; grey (unknown) counts as occupied too,
// unless the option says otherwise.
TEST(MapLoaderTest, NegateAndUnknownCells) {
  const std::string dir = OutputDir("map_negate");
  std::string pgm = "P5\n# binary\n3 1\n255\n";
  pgm += static_cast<char>(255);  // occupied with negate
  pgm += static_cast<char>(0);    // free
  pgm += static_cast<char>(100);  // p = 0.39: unknown
  WriteFile(dir + "/n.pgm", pgm);
  WriteFile(dir + "/n.yaml", "image: n.pgm\nresolution: 1.0\norigin: [0, 0, 0]\nnegate: 1\n");
  EXPECT_NEAR(geometry::Area(LoadWorld(dir + "/n.yaml").obstacles), 2.0, 1e-9);
  WorldLoadOptions options;
  options.map_unknown_is_occupied = false;
  EXPECT_NEAR(geometry::Area(LoadWorld(dir + "/n.yaml", options).obstacles), 1.0, 1e-9);
}

// Pixels touching only at corners give rings that are still simple.
TEST(MapLoaderTest, DiagonalPixelsGiveSimpleRings) {
  const std::string dir = OutputDir("map_checker");
  WriteFile(dir + "/c.pgm", "P2 4 4 1\n0 1 0 1\n1 0 1 0\n0 1 0 1\n1 0 1 0\n");
  WriteFile(dir + "/c.yaml", "image: c.pgm\nresolution: 1.0\norigin: [0, 0, 0]\n");
  const World world = LoadWorld(dir + "/c.yaml");
  EXPECT_NEAR(geometry::Area(world.obstacles), 8.0, 1e-9);
  testing::ExpectValidPolygons(world.obstacles);
}

}  // namespace
}  // namespace fleetmap::world
