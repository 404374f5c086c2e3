// Exports: JSON and GeoJSON parse back with the expected content; the ROS map_server raster
// has the right size, header and cell values, and the world library loads it back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "shared/map_io/map_export.hpp"
#include "shared/map_io/ros_map.hpp"
#include "shared/world/load_world.hpp"

namespace fleetmap::map_io {
namespace {

using geometry::EdgeKind;

// A 4 x 2 room seen from inside: walls FULL except a 1 m doorway (FREE) in the top wall, and
// a 1 x 1 column (FULL hole) in the middle.
struct Fixture {
  map::UnionMap um;
  map::LandmarkMap lm;
  map::Roadmap rm;
  Fixture() {
    geometry::LabelledPolygon room;
    room.outer.vertices = {{0, 0}, {4, 0}, {4, 2}, {2.5, 2}, {1.5, 2}, {0, 2}};
    room.outer.kinds = {EdgeKind::kFull, EdgeKind::kFull, EdgeKind::kFull,
                        EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFull};
    room.holes.push_back({{{3.0, 0.5}, {3.0, 1.5}, {3.5, 1.5}, {3.5, 0.5}},
                          std::vector<EdgeKind>(4, EdgeKind::kFull)});
    um.Add(room, 1);
    messages::LandmarkObservation o;
    o.class_name = "poster";
    o.probability = 0.7;
    o.position = {1.0, 0.0};
    lm.Add(o);
    rm.Connect(rm.AddMilestone({0.5, 1, 0}, 1), rm.AddMilestone({2, 1, 0}, 1));
  }
};

TEST(MapExportTest, JsonHasTheWholeMap) {
  Fixture f;
  const auto doc = nlohmann::json::parse(ToJson(f.um, f.lm, f.rm));
  EXPECT_EQ(doc["format"], "fleetmap-map");
  EXPECT_NEAR(doc["explored_area_m2"].get<double>(), 8.0 - 0.5, 1e-9);
  ASSERT_EQ(doc["polygons"].size(), 1u);
  const auto& outer = doc["polygons"][0]["outer"];
  EXPECT_EQ(outer["vertices"].size(), outer["kinds"].size());
  EXPECT_EQ(doc["polygons"][0]["holes"].size(), 1u);
  ASSERT_EQ(doc["free_edges"].size(), 1u);
  EXPECT_NEAR(doc["free_edges"][0]["length_m"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(doc["landmarks"][0]["class"], "poster");
  EXPECT_EQ(doc["roadmap"]["milestones"].size(), 2u);
  EXPECT_EQ(doc["roadmap"]["links"].size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(ToJson(f.um, f.lm, f.rm, -1)), doc);
}

TEST(MapExportTest, GeoJsonFeaturesHaveKinds) {
  Fixture f;
  const auto doc = nlohmann::json::parse(ToGeoJson(f.um, f.lm, f.rm));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  std::map<std::string, int> kinds;
  for (const auto& feature : doc["features"]) {
    EXPECT_EQ(feature["type"], "Feature");
    kinds[feature["properties"]["kind"]]++;
    if (feature["properties"]["kind"] == "explored") {
      const auto& rings = feature["geometry"]["coordinates"];
      ASSERT_EQ(rings.size(), 2u);  // outer and the column
      EXPECT_EQ(rings[0].front(), rings[0].back());
    }
  }
  EXPECT_EQ(kinds["explored"], 1);
  EXPECT_EQ(kinds["free_edge"], 1);
  EXPECT_EQ(kinds["full_edge"], 2);  // the outer wall (one chain round the doorway) and the column
  EXPECT_EQ(kinds["landmark"], 1);
  EXPECT_EQ(kinds["milestone"], 2);
  EXPECT_EQ(kinds["roadmap"], 1);
}

TEST(MapExportTest, RosMapHasSizeHeaderAndCells) {
  Fixture f;
  RosMapOptions o;
  o.resolution_m = 0.05;
  o.margin_m = 0.5;
  o.wall_thickness_m = 0.1;
  const RosMap m = ToRosMap(f.um, o);
  EXPECT_EQ(m.width, 4.0 / 0.05 + 2 * (0.6 / 0.05));
  EXPECT_EQ(m.height, 2.0 / 0.05 + 2 * (0.6 / 0.05));
  const std::string header = "P5\n" + std::to_string(m.width) + " " + std::to_string(m.height) + "\n255\n";
  ASSERT_EQ(m.pgm.size(), header.size() + std::size_t(m.width * m.height));
  EXPECT_EQ(std::string(m.pgm.begin(), m.pgm.begin() + long(header.size())), header);
  const auto at = [&](double x, double y) {
    const int c = int((x - m.origin.x()) / o.resolution_m);
    const int r = m.height - 1 - int((y - m.origin.y()) / o.resolution_m);
    return m.cells[std::size_t(r * m.width + c)];
  };
  EXPECT_EQ(at(1.0, 1.0), kRosFree);
  EXPECT_EQ(at(1.0, 0.01), kRosOccupied);   // bottom wall
  EXPECT_EQ(at(2.0, 1.99), kRosFree);       // doorway: FREE edge, not drawn
  EXPECT_EQ(at(3.25, 1.0), kRosUnknown);    // inside the column
  EXPECT_EQ(at(-0.3, 1.0), kRosUnknown);    // outside
  EXPECT_NE(m.yaml.find("image: map.pgm"), std::string::npos);
  EXPECT_NE(m.yaml.find("resolution: 0.05"), std::string::npos);
  o.resolution_m = 0.0;
  EXPECT_THROW(ToRosMap(f.um, o), std::invalid_argument);
  o.resolution_m = 1e-6;
  EXPECT_THROW(ToRosMap(f.um, o), std::invalid_argument);  // too many pixels
}

TEST(MapExportTest, WorldLoaderReadsTheRosMapBack) {
  Fixture f;
  const RosMap m = ToRosMap(f.um);
  const std::filesystem::path dir = std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / "map_export";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "map.pgm", std::ios::binary)
      .write(reinterpret_cast<const char*>(m.pgm.data()), long(m.pgm.size()));
  std::ofstream(dir / "map.yaml") << m.yaml;
  const world::World w = world::LoadWorld((dir / "map.yaml").string());
  // Unknown counts as occupied: the free part of the loaded world is the explored room.
  EXPECT_NEAR(w.bounds.Width(), m.width * 0.05, 1e-6);
  EXPECT_FALSE(geometry::Contains(w.obstacles, {1.0, 1.0}));
  EXPECT_TRUE(geometry::Contains(w.obstacles, {3.25, 1.0}));
}

}  // namespace
}  // namespace fleetmap::map_io
