// `fleetmap explore` (ARCHITECTURE.md "Command-line and output contract"): exit 0 on OK with
// metrics.json, map.json and map.svg written and the contract's keys present; exit 2 on bad
// input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const std::string kSource = FLEETMAP_SOURCE_DIR;
const std::string kOut = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/explore_cli";

int Explore(const std::string& flags) {
  const std::string cmd = std::string(FLEETMAP_BINARY) + " --log-level warn explore " + flags +
                          " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExploreCli, TwoRoomsWritesTheContractOutputs) {
  std::filesystem::remove_all(kOut);
  ASSERT_EQ(Explore("--world " + kSource + "/config/worlds/two_rooms.yaml --out " + kOut +
                    " --config " + kSource + "/config/sensors/default.yaml --seed 2" +
                    " --strategy paper-predicted --odometry-noise-scale 0.01"),
            0);
  std::ifstream in(kOut + "/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  for (const char* key : {"outcome", "coverage", "distance_m", "distance_to_90_m",
                          "distance_to_99_m", "sensing_operations", "rotation_rad", "map_iou",
                          "wall_error_m", "localization_error_m", "decision_ms", "overlap",
                          "robots", "free_edges"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["outcome"], "OK");
  EXPECT_TRUE(m["decision_ms"].contains("median"));
  EXPECT_TRUE(m["decision_ms"].contains("p99"));
  ASSERT_EQ(m["robots"].size(), 1u);
  EXPECT_TRUE(m["robots"][0].contains("explored_area_m2"));
  std::ifstream map_in(kOut + "/map.json");
  const nlohmann::json map = nlohmann::json::parse(map_in);
  EXPECT_FALSE(map["polygons"].empty());
  EXPECT_FALSE(map["roadmap"]["milestones"].empty());
  EXPECT_TRUE(std::filesystem::file_size(kOut + "/map.svg") > 1000);
}

// The `robot` keys reach the planner: a 0.64 m door, mapped narrower from 3.5 m away, is
// impassable to C_r- with the default 0.05 m margin alone, and passable with 0.02 m or with the
// default narrow retry (0.01 m) once nothing else is left. Free space is trusted to the full
// 8 m range here (min_obstacle_width_m 0), as when the door was measured: with the default
// 5.7 m the robot maps the door from nearer, wider, and passes it with 0.05 m alone.
TEST(ExploreCli, TheMarginKeysDecideWhetherANarrowDoorIsPassed) {
  const std::string world = std::string(FLEETMAP_TEST_DATA_DIR) + "/worlds/narrow_door_064.yaml";
  const auto coverage = [&](const std::string& name, const std::string& robot_yaml) {
    const std::string dir = kOut + "_margin_" + name;
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/robot.yaml")
        << "local_region:\n  min_obstacle_width_m: 0\nrobot:\n" << robot_yaml;
    EXPECT_EQ(Explore("--world " + world + " --out " + dir + " --config " + dir +
                      "/robot.yaml --no-odometry-noise --no-matching"),
              0)
        << name;
    std::ifstream in(dir + "/metrics.json");
    return nlohmann::json::parse(in)["coverage"].get<double>();
  };
  EXPECT_LT(coverage("strict", "  safety_margin_m: 0.05\n  narrow_margin_m: -1\n"), 0.7);
  EXPECT_GT(coverage("small", "  safety_margin_m: 0.02\n  narrow_margin_m: -1\n"), 0.99);
  EXPECT_GT(coverage("retry", "  safety_margin_m: 0.05\n"), 0.99);
}

TEST(ExploreCli, MaxStepsOneGivesExitOne) {
  EXPECT_EQ(Explore("--world " + kSource + "/config/worlds/two_rooms.yaml --out " + kOut +
                    "_nok --max-steps 1"),
            1);
  EXPECT_TRUE(std::filesystem::exists(kOut + "_nok/metrics.json"));
}

TEST(ExploreCli, BadInputGivesExitTwo) {
  EXPECT_EQ(Explore("--world /nonexistent/world.yaml --out " + kOut + "_bad"), 2);
  EXPECT_EQ(Explore("--world " + std::string(FLEETMAP_TEST_DATA_DIR) +
                    "/bad_worlds/bad_syntax.yaml --out " + kOut + "_bad"), 2);
  EXPECT_EQ(Explore("--world " + kSource + "/config/worlds/two_rooms.yaml --out " + kOut +
                    "_bad --strategy sideways"), 2);
  EXPECT_EQ(Explore("--world " + kSource + "/config/worlds/two_rooms.yaml --out " + kOut +
                    "_bad --edge-change -1"), 2);
  EXPECT_EQ(Explore("--out " + kOut + "_bad"), 2);  // --world missing
}

}  // namespace
