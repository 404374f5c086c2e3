// The benchmark's run list (shared/bench/bench_plan.hpp): the cross product and its order,
// run ids, sensor labels and overrides, and the errors that name the flag at fault.
#include "shared/bench/bench_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "shared/bench/bench_runner.hpp"
#include "shared/common/errors.hpp"

namespace fleetmap::bench {
namespace {

const std::string kSource = FLEETMAP_SOURCE_DIR;

// The ConfigError's message of PlanRuns(r), or "no error".
std::string PlanError(const BenchRequest& r) {
  try {
    PlanRuns(r);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

BenchRequest TwoRooms() {
  BenchRequest r;
  r.worlds = {kSource + "/config/worlds/two_rooms.yaml"};
  return r;
}

TEST(BenchPlan, CrossProductWorldsOutermostSeedsInnermost) {
  BenchRequest r = TwoRooms();
  r.worlds.push_back(kSource + "/config/worlds/kth_demo.yaml");
  r.strategies = {"paper", "nearest-frontier", "gain-distance"};
  r.seeds = {3, 4};
  const std::vector<RunSpec> runs = PlanRuns(r);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].id, "two_rooms_paper_3");
  EXPECT_EQ(runs[1].id, "two_rooms_paper_4");
  EXPECT_EQ(runs[2].id, "two_rooms_nearest-frontier_3");
  EXPECT_EQ(runs[2].planner_strategy, planner::Strategy::kNearestFrontier);
  EXPECT_EQ(runs[6].world_name, "kth_demo");
  EXPECT_EQ(runs[11].planner_strategy, planner::Strategy::kGainMinusDistance);
}

TEST(BenchPlan, DirectoryGivesEverySortedWorldFile) {
  const std::vector<std::string> worlds = ExpandWorldPaths({kSource + "/config/worlds/kth"});
  ASSERT_EQ(worlds.size(), 16u);  // the README is not a world file
  EXPECT_TRUE(std::is_sorted(worlds.begin(), worlds.end()));
}

TEST(BenchPlan, SensorVariantsGetLabelsAndIdsWhenSeveral) {
  BenchRequest r = TwoRooms();
  r.strategies = {"paper"};
  r.sensors = {kSource + "/config/sensors/default.yaml"};
  r.fovs_deg = {180, 360};
  r.ranges_m = {4, 8.5};
  const std::vector<RunSpec> runs = PlanRuns(r);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].sensor.Label(), "default_fov180_r4");
  EXPECT_EQ(runs[3].id, "two_rooms_paper_1_default_fov360_r8.5");
  EXPECT_EQ(SensorVariant{}.Label(), "default");
}

TEST(BenchPlan, LoadSensorVariantOverridesTheLaser) {
  const SensorVariant omni{kSource + "/config/sensors/default.yaml", 360.0, 16.0};
  const config::SensorConfig s = LoadSensorVariant(omni);
  EXPECT_NEAR(s.laser.field_of_view_rad, 2.0 * std::numbers::pi, 1e-12);
  EXPECT_EQ(s.laser.num_beams, 360u);
  EXPECT_DOUBLE_EQ(s.laser.range_max, 16.0);
  const config::SensorConfig half = LoadSensorVariant({"", 270.0, 0.0});
  EXPECT_EQ(half.laser.num_beams, 271u);
  EXPECT_DOUBLE_EQ(half.laser.range_max, config::SensorConfig{}.laser.range_max);
  EXPECT_THROW(LoadSensorVariant({"", 0.0, 0.01}), ConfigError);  // below range_min
}

TEST(BenchPlan, FleetSizesAreTheInnermostLoopWithTheirOwnIdsAndLabels) {
  BenchRequest r = TwoRooms();
  r.strategies = {"paper-predicted", "nearest-frontier"};
  r.robots = {1, 4};
  const std::vector<RunSpec> runs = PlanRuns(r);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].id, "two_rooms_paper-predicted_1_k1");
  EXPECT_EQ(runs[1].id, "two_rooms_paper-predicted_1_k4");
  EXPECT_EQ(runs[1].robots, 4u);
  EXPECT_EQ(runs[0].Label(), "paper-predicted, 1 robot");
  EXPECT_EQ(runs[3].Label(), "nearest-frontier, 4 robots");
  const std::vector<RunSpec> single = PlanRuns(TwoRooms());
  EXPECT_EQ(single.front().robots, 0u);
  EXPECT_EQ(single.front().Label(), "paper");  // in-process runs keep the strategy's name
}

TEST(BenchPlan, FleetRequestsRefuseWhatTheSimCannotRun) {
  BenchRequest r = TwoRooms();
  r.strategies = {"paper-predicted"};
  r.robots = {0};
  EXPECT_NE(PlanError(r).find("--robots: 0 is not in 1..64"), std::string::npos) << PlanError(r);
  r.robots = {2, 2};
  EXPECT_NE(PlanError(r).find("--robots"), std::string::npos) << PlanError(r);
  r.robots = {2};
  r.strategies = {"paper"};  // the glimpse mode is in-process only
  EXPECT_NE(PlanError(r).find("'paper' cannot run with --robots"), std::string::npos)
      << PlanError(r);
  r.strategies = {"paper-predicted"};
  r.fovs_deg = {360};
  EXPECT_NE(PlanError(r).find("--fov-deg"), std::string::npos) << PlanError(r);
  r.fovs_deg.clear();
  r.edge_change_m = 0.5;
  EXPECT_NE(PlanError(r).find("--edge-change"), std::string::npos) << PlanError(r);
  r.edge_change_m = 0.0;
  EXPECT_EQ(PlanError(r), "no error");
}

TEST(BenchPlan, BadRequestsNameTheFlag) {
  BenchRequest r = TwoRooms();
  r.strategies = {"paper", "sideways"};
  EXPECT_NE(PlanError(r).find("--strategies: 'sideways'"), std::string::npos) << PlanError(r);
  r = TwoRooms();
  r.worlds = {"/nonexistent/world.yaml"};
  EXPECT_NE(PlanError(r).find("--worlds"), std::string::npos);
  r = TwoRooms();
  r.fovs_deg = {400};
  EXPECT_NE(PlanError(r).find("--fov-deg"), std::string::npos);
  r = TwoRooms();
  r.seeds = {1, 1};
  EXPECT_NE(PlanError(r).find("--seeds"), std::string::npos);
  r = TwoRooms();
  r.sensors = {"/nonexistent.yaml"};
  EXPECT_NE(PlanError(r).find("--sensors"), std::string::npos);
  r = TwoRooms();
  r.max_steps = 0;
  EXPECT_NE(PlanError(r).find("--max-steps"), std::string::npos);
  r = TwoRooms();
  r.max_seconds = -1.0;
  EXPECT_NE(PlanError(r).find("--max-seconds"), std::string::npos);
  r = TwoRooms();
  r.edge_change_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(PlanError(r).find("--edge-change"), std::string::npos);
  r = TwoRooms();
  r.worlds.push_back(r.worlds.front());
  EXPECT_NE(PlanError(r).find("two worlds named"), std::string::npos);
}

}  // namespace
}  // namespace fleetmap::bench
