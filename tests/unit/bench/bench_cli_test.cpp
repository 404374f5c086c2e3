// `fleetmap bench` end to end (issue 3, section 5): a tiny bench on two_rooms with two
// strategies writes runs.csv with one row per run and the contract's columns, summary.md with
// its tables, SVG figures that parse as XML and each run's folder, and --report-from rebuilds
// the same runs.csv from runs.json; with --robots each run is a `fleetmap sim` over DDS; bad
// flags exit 2 with a message naming the flag.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kSource = FLEETMAP_SOURCE_DIR;
const std::string kOut = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/bench_cli";

int Bench(const std::string& flags, const std::string& log) {
  const std::string cmd = std::string(FLEETMAP_BINARY) + " bench " + flags + " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

TEST(BenchCli, TwoRoomsTwoStrategiesWritesEveryOutput) {
  std::filesystem::remove_all(kOut);
  const std::string log = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/bench_cli.log";
  const int rc = Bench("--worlds " + kSource + "/config/worlds/two_rooms.yaml --strategies " +
                           "paper-predicted,nearest-frontier --seeds 1 --no-odometry-noise " +
                           "--sensors " + kSource + "/config/sensors/default.yaml --out " + kOut,
                       log);
  ASSERT_TRUE(rc == 0 || rc == 1) << Read(log);
  std::ifstream csv(kOut + "/runs.csv");
  std::string header, row;
  ASSERT_TRUE(std::getline(csv, header));
  const std::vector<std::string> columns = Split(header);
  for (const char* c :
       {"id", "world", "strategy", "seed", "outcome", "coverage", "distance_m", "distance_to_90_m",
        "distance_to_99_m", "sensing_operations", "rotation_rad", "map_iou", "wall_error_m",
        "localization_error_m", "decision_ms_median", "safe_region_violations", "wall_crossings"})
    EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  std::vector<std::string> ids;
  while (std::getline(csv, row)) ids.push_back(Split(row).at(0));
  EXPECT_EQ(ids, (std::vector<std::string>{"two_rooms_paper-predicted_1",
                                           "two_rooms_nearest-frontier_1"}));
  const std::string md = Read(kOut + "/summary.md");
  EXPECT_NE(md.find("| strategy | sensor | runs |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Sensing operations per world"), std::string::npos);
  for (const char* svg :
       {"coverage_vs_distance.svg", "coverage_vs_sensing.svg", "decision_ms_vs_regions.svg",
        "runs/two_rooms_paper-predicted_1/map.svg"}) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile((kOut + "/" + svg).c_str()), tinyxml2::XML_SUCCESS) << svg;
    ASSERT_NE(doc.RootElement(), nullptr) << svg;
    EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  }
  EXPECT_TRUE(std::filesystem::exists(kOut + "/runs.json"));
  EXPECT_TRUE(std::filesystem::exists(kOut + "/decision_ms_vs_regions.csv"));
  EXPECT_TRUE(std::filesystem::exists(kOut + "/runs/two_rooms_nearest-frontier_1/metrics.json"));
  // The reports rebuilt from runs.json alone hold the same rows.
  EXPECT_EQ(Bench("--report-from " + kOut + "/runs.json --out " + kOut + "_report", log), rc)
      << Read(log);
  EXPECT_EQ(Read(kOut + "_report/runs.csv"), Read(kOut + "/runs.csv"));
}

// --robots (issue 4, section 6): every run is a real `fleetmap sim` (central_planner and K
// robot_agent processes over DDS on loopback); runs.json keeps the fleet size, the per-robot
// metrics, the fleet figures and the planner's decision times, and summary.md has the fleet table.
TEST(BenchCli, FleetSizesRunAsSimsOverDds) {
  const std::string out = kOut + "_fleet";
  std::filesystem::remove_all(out);
  const std::string log = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/bench_cli_fleet.log";
  const int rc = Bench("--robots 1,2 --worlds " + kSource + "/config/worlds/two_rooms.yaml " +
                           "--no-odometry-noise --max-seconds 90 --jobs 2 --out " + out,
                       log);
  ASSERT_TRUE(rc == 0 || rc == 1) << Read(log);
  std::ifstream in(out + "/runs.json");
  ASSERT_TRUE(in) << Read(log);
  const nlohmann::json runs = nlohmann::json::parse(in).at("runs");
  ASSERT_EQ(runs.size(), 2u) << Read(log);
  for (std::size_t i = 0; i < 2; ++i) {
    const nlohmann::json& r = runs.at(i);
    const std::size_t k = i + 1;
    EXPECT_EQ(r.at("id"), "two_rooms_paper-predicted_1_k" + std::to_string(k));
    EXPECT_EQ(r.at("robots"), k);
    EXPECT_EQ(r.at("error"), "") << Read(log);
    const nlohmann::json& m = r.at("metrics");
    EXPECT_EQ(m.at("robots").size(), k);
    EXPECT_GT(m.at("coverage").get<double>(), 0.9) << r.at("id");
    EXPECT_GT(r.at("fleet").at("latency_ms_median").get<double>(), 0.0);
    EXPECT_GT(r.at("fleet").at("planner_rss_mib").get<double>(), 0.0);
    EXPECT_GT(r.at("fleet").at("agent_rss_mib_max").get<double>(), 0.0);
    EXPECT_FALSE(r.at("decisions").empty());
    EXPECT_TRUE(std::filesystem::exists(out + "/runs/" + r.at("id").get<std::string>() + "/logs"));
  }
  const std::string md = Read(out + "/summary.md");
  EXPECT_NE(md.find("## Fleet runs over DDS"), std::string::npos) << md;
  EXPECT_NE(md.find("| two_rooms | default | paper-predicted | 2 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| paper-predicted, 2 robots | default |"), std::string::npos) << md;
  EXPECT_EQ(Read(log).find("XMLPARSER"), std::string::npos)
      << "the DDS profiles must be loaded once per process: " << Read(log);
}

// A fleet run that cannot start (no room for 64 separated robots in two_rooms) is one ERROR row
// with the reason, not a crash or a lost benchmark: exit 1, every report written.
TEST(BenchCli, AFleetRunThatCannotStartIsAnErrorRow) {
  const std::string out = kOut + "_fleet_error";
  std::filesystem::remove_all(out);
  const std::string log = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/bench_cli_fleet_error.log";
  EXPECT_EQ(
      Bench("--robots 64 --worlds " + kSource + "/config/worlds/two_rooms.yaml --out " + out, log),
      1)
      << Read(log);
  std::ifstream in(out + "/runs.json");
  ASSERT_TRUE(in) << Read(log);
  const nlohmann::json run = nlohmann::json::parse(in).at("runs").at(0);
  EXPECT_NE(run.at("error").get<std::string>().find("room for only"), std::string::npos)
      << run.dump();
  EXPECT_EQ(run.at("metrics").at("outcome"), "ERROR");
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.md"));
}

TEST(BenchCli, BadFlagsExitTwoNamingTheFlag) {
  const std::string log = std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/bench_cli_bad.log";
  const std::string world = " --worlds " + kSource + "/config/worlds/two_rooms.yaml";
  EXPECT_EQ(Bench(world + " --strategies paper,sideways --out " + kOut + "_bad", log), 2);
  EXPECT_NE(Read(log).find("--strategies: 'sideways'"), std::string::npos) << Read(log);
  EXPECT_EQ(Bench(world + " --fov-deg 0 --out " + kOut + "_bad", log), 2);
  EXPECT_NE(Read(log).find("--fov-deg"), std::string::npos) << Read(log);
  EXPECT_EQ(Bench("--worlds /nonexistent --out " + kOut + "_bad", log), 2);
  EXPECT_EQ(Bench(world + " --seeds one --out " + kOut + "_bad", log), 2);
  EXPECT_EQ(Bench(world, log), 2);  // --out missing
  EXPECT_EQ(Bench(world + " --robots 0 --out " + kOut + "_bad", log), 2);
  EXPECT_NE(Read(log).find("--robots: 0 is not in 1..64"), std::string::npos) << Read(log);
  EXPECT_EQ(Bench(world + " --robots 2 --strategies paper --out " + kOut + "_bad", log), 2);
  EXPECT_NE(Read(log).find("cannot run with --robots"), std::string::npos) << Read(log);
}

}  // namespace
