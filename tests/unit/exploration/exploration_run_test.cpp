// Whole EXPLORATION(R, W) runs (issue 3, section 4) on the shipped worlds: the two-room world
// and a real KTH floor end OK, the planned paths stay inside C_r-, the true robot never
// crosses a true wall, and the same seed gives the same run bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "shared/config/sensor_config.hpp"
#include "shared/exploration/exploration_figure.hpp"
#include "shared/exploration/exploration_json.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/world/load_world.hpp"

namespace fleetmap::exploration {
namespace {

const std::string kSource = FLEETMAP_SOURCE_DIR;

config::SensorConfig Sensors() {
  return config::LoadSensorConfig(kSource + "/config/sensors/default.yaml");
}

world::World World(const std::string& relative) {
  return world::LoadWorld(kSource + "/config/worlds/" + relative);
}

// The sensor file's documented odometry noise (localisation_run_test.cpp checks the map).
ExplorationOptions Options(planner::Strategy strategy, std::uint64_t seed = 1) {
  ExplorationOptions o;
  o.strategy = strategy;
  o.seed = seed;
  o.odometry_noise_scale = 1.0;
  o.max_steps = 150;
  return o;
}

void SaveFigure(const ExplorationRun& run, const std::string& name) {
  std::filesystem::create_directories(FLEETMAP_TEST_OUTPUT_DIR);
  DrawExploration(run, {name}).Save(std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/" + name + ".svg");
}

void Print(const std::string& name, const RunMetrics& m) {
  std::cout << name << ": " << m.outcome << " (" << m.reason << ") coverage " << m.coverage
            << ", steps " << m.steps << ", sensing " << m.sensing_operations << ", distance "
            << m.distance_m << " m, wall error " << m.wall_error_m << " m, localisation "
            << m.localization_error_m << " m\n";
}

void ExpectSafe(const ExplorationRun& run) {
  EXPECT_GT(run.safety().paths_checked, 0u);
  EXPECT_EQ(run.safety().safe_region_violations, 0u);
  EXPECT_EQ(run.safety().wall_crossings, 0u);
}

TEST(ExplorationRun, TwoRoomsEndsOkWithTheGlimpseStrategy) {
  ExplorationRun run(World("two_rooms.yaml"), Sensors(), Options(planner::Strategy::kPaperGlimpse));
  EXPECT_EQ(run.Run(), Outcome::kOk) << run.reason();
  const RunMetrics m = ComputeMetrics(run);
  Print("two_rooms paper", m);
  SaveFigure(run, "exploration_two_rooms_glimpse");
  EXPECT_GE(m.coverage, 0.95);
  ExpectSafe(run);
  EXPECT_GT(m.glimpses, 0u);
  EXPECT_LT(m.wall_error_m, 0.10);
  EXPECT_GT(run.map().landmarks().size(), 0u);
  EXPECT_EQ(run.map().milestones().size(), m.sensing_operations);
  EXPECT_FALSE(run.map().roadmap().empty());
  for (const FreeEdgeReport& e : m.free_edges) EXPECT_NE(e.verdict, EdgeVerdict::kNotReached);
}

TEST(ExplorationRun, TwoRoomsEndsOkWithPredictedPerception) {
  ExplorationRun run(World("two_rooms.yaml"), Sensors(),
                     Options(planner::Strategy::kPaperPredicted));
  EXPECT_EQ(run.Run(), Outcome::kOk) << run.reason();
  const RunMetrics m = ComputeMetrics(run);
  Print("two_rooms paper-predicted", m);
  EXPECT_GE(m.coverage, 0.95);
  EXPECT_EQ(m.glimpses, 0u);
  ExpectSafe(run);
}

TEST(ExplorationRun, SameSeedSameRunBitForBit) {
  const world::World world = World("two_rooms.yaml");
  const auto run_once = [&](std::uint64_t seed) {
    auto run = std::make_unique<ExplorationRun>(world, Sensors(),
                                                Options(planner::Strategy::kPaperGlimpse, seed));
    run->Run();
    return run;
  };
  const auto a = run_once(1), b = run_once(1), c = run_once(2);
  ASSERT_EQ(a->true_trajectory().size(), b->true_trajectory().size());
  for (std::size_t i = 0; i < a->true_trajectory().size(); ++i) {
    EXPECT_EQ(a->true_trajectory()[i].x, b->true_trajectory()[i].x);
    EXPECT_EQ(a->true_trajectory()[i].y, b->true_trajectory()[i].y);
    EXPECT_EQ(a->true_trajectory()[i].theta, b->true_trajectory()[i].theta);
    EXPECT_EQ(a->estimated_trajectory()[i].x, b->estimated_trajectory()[i].x);
  }
  nlohmann::json ma = MetricsToJson(ComputeMetrics(*a)), mb = MetricsToJson(ComputeMetrics(*b));
  ma.erase("decision_ms");  // wall-clock time: the only part allowed to differ
  mb.erase("decision_ms");
  EXPECT_EQ(ma.dump(), mb.dump());
  EXPECT_EQ(MapToJson(*a).dump(), MapToJson(*b).dump());
  // Another seed gives another run (so the comparison above can fail).
  EXPECT_NE(MapToJson(*a)["trajectory"].dump(), MapToJson(*c)["trajectory"].dump());
}

TEST(ExplorationRun, StopFlagEndsTheRunAfterTheCurrentStep) {
  std::atomic<bool> stop{true};
  ExplorationOptions o = Options(planner::Strategy::kPaperPredicted);
  o.stop_flag = &stop;
  ExplorationRun run(World("two_rooms.yaml"), Sensors(), o);
  EXPECT_EQ(run.Run(), Outcome::kNok);
  EXPECT_EQ(run.reason(), "interrupted");
  EXPECT_EQ(run.steps().size(), 1u);
  bool not_reached = false;
  for (const FreeEdgeReport& e : run.free_edge_report())
    not_reached = not_reached || e.verdict == EdgeVerdict::kNotReached;
  EXPECT_TRUE(not_reached);  // the free edges left are reported with their reason
}

TEST(ExplorationRun, MaxStepsGivesNok) {
  ExplorationOptions o = Options(planner::Strategy::kNearestFrontier);
  o.max_steps = 2;
  ExplorationRun run(World("two_rooms.yaml"), Sensors(), o);
  EXPECT_EQ(run.Run(), Outcome::kNok);
  EXPECT_NE(run.reason().find("max_steps"), std::string::npos);
  EXPECT_EQ(run.steps().size(), 2u);
}

// A real floor plan (KTH, Aydemir et al. 2012), 180-degree 8 m laser, scan matching on,
// perfect odometry (with the documented noise the floor's large hall, where the 8 m laser
// sees little while the robot turns, leaves some seeds at 20-30 cm of wall error; see
// docs/measurements.md, "Localisation under odometry noise"). Even with perfect odometry one
// accepted match in the hall can turn the pose by 2 degrees (docs/benchmark.md, problem 1):
// about one seed in six then ends at 97 % with 10-13 cm of wall error, so three seeds run,
// every one OK and safe, at least 95 %, and their median at least 99 %.
TEST(ExplorationRun, KthFloorEndsOk) {
  std::vector<double> coverage;
  for (const std::uint64_t seed : {1, 2, 3}) {
    ExplorationOptions o = Options(planner::Strategy::kPaperPredicted, seed);
    o.odometry_noise = false;
    o.max_steps = 200;
    ExplorationRun run(World("kth/50055647.world"), Sensors(), o);
    EXPECT_EQ(run.Run(), Outcome::kOk) << "seed " << seed << ": " << run.reason();
    const RunMetrics m = ComputeMetrics(run);
    Print("kth/50055647 paper-predicted seed " + std::to_string(seed), m);
    if (seed == 1) SaveFigure(run, "exploration_kth_50055647");
    coverage.push_back(m.coverage);
    EXPECT_GE(m.coverage, 0.95) << "seed " << seed;
    ExpectSafe(run);
    if (m.coverage >= 0.99) {
      EXPECT_GE(m.distance_to_99_m, m.distance_to_90_m) << "seed " << seed;
    }
    EXPECT_GT(m.distance_to_90_m, 0.0) << "seed " << seed;
  }
  std::sort(coverage.begin(), coverage.end());
  EXPECT_GE(coverage[1], 0.99);
}

// KTH 50057024, seed 2: the start lies 0.3 m from a wall's end and the robot faces it. Its first
// region's C_r- does not reach it, so every free edge is unreachable; without the turn-around
// (TurnAroundWhenStuck) the run ended "OK" at 0.49 % after one scan.
TEST(ExplorationRun, ARobotStuckAtItsStartTurnsAroundAndGoesOn) {
  ExplorationOptions o = Options(planner::Strategy::kPaperPredicted, 2);
  o.odometry_noise = false;
  o.matching_enabled = false;
  o.max_steps = 5;
  ExplorationRun run(World("kth/50057024.world"), Sensors(), o);
  run.Run();
  const RunMetrics m = ComputeMetrics(run);
  Print("kth/50057024 seed 2, 5 steps", m);
  EXPECT_EQ(m.turn_arounds, 1u);
  EXPECT_EQ(m.steps, 5u);
  EXPECT_GT(m.coverage, 0.01);  // 0.49 % when it stayed
  ExpectSafe(run);
  // The turn-around is a recovery, not a rule: strict_novalid (the paper's NOK at the first
  // NOVALID) keeps the robot where it stands.
  o.strict_novalid = true;
  ExplorationRun strict(World("kth/50057024.world"), Sensors(), o);
  EXPECT_EQ(strict.Run(), Outcome::kNok);
  EXPECT_EQ(ComputeMetrics(strict).turn_arounds, 0u);
}

}  // namespace
}  // namespace fleetmap::exploration
