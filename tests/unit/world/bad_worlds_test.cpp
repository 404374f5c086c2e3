#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/world/load_world.hpp"
#include "tests/unit/world/world_test_util.hpp"

namespace fleetmap::world {
namespace {

struct BadWorld {
  const char* file;
  std::vector<std::string> expected;  // substrings of what()
  const char* named = nullptr;        // the file the message names, when not `file`
};

// Every broken file in tests/data/bad_worlds/ with the fault its error must name.
const std::vector<BadWorld>& BadWorlds() {
  static const std::vector<BadWorld> cases{
      {"missing_thickness.yaml", {":4:", "walls[1].thickness", "missing"}},
      {"negative_thickness.yaml", {"walls[0].thickness", "must be positive"}},
      {"nan_coordinate.yaml", {"obstacles[0][1][0]", "not a finite number"}},
      {"non_numeric.yaml", {"landmarks[0].pose[1]", "not a finite number"}},
      {"bad_syntax.yaml", {"YAML syntax error"}},
      {"unknown_key.yaml", {"wals", "unknown key"}},
      {"missing_base.yaml", {":1:", "key 'base'", "does_not_exist.world", "not found"}},
      {"base_cycle.yaml", {"base", "nested"}},
      {"self_intersecting.yaml", {"obstacles[0]", "not simple"}},
      {"duplicate_landmark.yaml", {"landmarks[1].id", "duplicate"}},
      {"short_start.yaml", {"starts[0]", "expected 3 numbers"}},
      {"empty_world.yaml", {"neither obstacles nor bounds"}},
      {"truncated.world", {"XML error"}},
      {"negative_box.world", {":6:", "Wall_0", "<size>", "negative box size"}},
      {"bad_pose.world", {":7:", "<pose>", "expected 6 numbers"}},
      {"nan_pose.world", {"Wall_0", "<pose>", "finite"}},
      {"missing_size.world", {"<size>", "missing"}},
      {"no_boxes.world", {"no <model>/<link>/<collision> with a <box>"}},
      {"not_sdf.world", {"not <sdf>"}},
      {"truncated_map.yaml", {"truncated: expected 12 bytes, found 3"}, "truncated.pgm"},
      {"wrong_magic_map.yaml", {"magic 'P6'"}, "wrong_magic.pgm"},
      {"missing_image_map.yaml", {"key 'image'", "no_such_image.pgm", "not found"}},
      {"bad_resolution_map.yaml", {"key 'resolution'", "must be positive"}},
      {"short_origin_map.yaml", {"key 'origin'", "expected 3 numbers"}},
      {"bad_thresholds_map.yaml", {"free_thresh <= occupied_thresh"}},
      {"bad_plain_map.yaml", {"pixel data", "pixel value"}, "bad_plain.pgm"},
      {"bad_json.json", {"JSON error"}},
      {"missing_verts.json", {"'verts'", "missing"}},
      {"bad_vertex.json", {"verts[2]", "two numbers"}},
      {"too_few_verts.json", {"fewer than 3"}},
      {"world.txt", {"unknown world file extension '.txt'"}},
      {"no_such_file.world", {"no_such_file.world", "cannot open"}},
      {"no_such_file.yaml", {"no_such_file.yaml", "cannot open"}},
      {"no_such_file.json", {"no_such_file.json", "cannot open"}},
  };
  return cases;
}

TEST(BadWorldsTest, EveryBrokenFileGivesAnInputErrorNamingFileAndFault) {
  for (const BadWorld& bad : BadWorlds()) {
    SCOPED_TRACE(bad.file);
    const std::string path = testing::BadWorldPath(bad.file);
    try {
      LoadWorld(path);
      ADD_FAILURE() << "no error for " << bad.file;
    } catch (const InputError& e) {
      const std::string what = e.what();
      const std::string named = "bad_worlds/" + std::string(bad.named ? bad.named : bad.file);
      EXPECT_NE(what.find(named), std::string::npos) << what;
      for (const std::string& s : bad.expected)
        EXPECT_NE(what.find(s), std::string::npos) << "'" << s << "' not in: " << what;
    }
  }
}

TEST(BadWorldsTest, EveryFileInTheFolderIsCovered) {
  std::size_t files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(FLEETMAP_TEST_DATA_DIR) + "/bad_worlds")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".pgm" || name == "README.md") continue;
    ++files;
    bool listed = false;
    for (const BadWorld& bad : BadWorlds()) listed = listed || name == bad.file;
    EXPECT_TRUE(listed) << name;
  }
  EXPECT_GE(files, 30u);
}

}  // namespace
}  // namespace fleetmap::world
