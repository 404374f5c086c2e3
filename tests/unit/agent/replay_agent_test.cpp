// The replay backend under the agent service (issue 4, section 2): a real CARMEN log (Radish
// ACES, tests/data/laser) drives the agent; its scans go through the same pipeline, the
// logged motion arrives as odometry with Pioneer-class noise drawn on top, and scan matching
// keeps the estimate near the log's corrected pose, which dead reckoning alone does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "central_planner/service/planner_service.hpp"
#include "robot_agent/service/agent_service.hpp"
#include "robot_agent/service/replay_backend.hpp"
#include "shared/io/carmen_log.hpp"

namespace fleetmap::agent {
namespace {

const std::string kLog = std::string(FLEETMAP_SOURCE_DIR) + "/tests/data/laser/aces-corrected.log.gz";

std::vector<ReplayFrame> Frames(std::size_t count) {
  io::CarmenReadOptions read;
  read.max_scans = count;
  std::vector<ReplayFrame> frames;
  for (const io::CarmenScan& s : io::ReadCarmenLog(kLog, read))
    frames.push_back({s.scan, s.odometry, s.pose});
  return frames;
}

struct ReplayRun {
  std::size_t steps = 0;
  double worst_error_m = 0.0;
  double final_error_m = 0.0;
  double distance_m = 0.0;
  messages::RobotMode mode = messages::RobotMode::kIdle;
};

// The agent replays `frames` frames; every `spacing_m` of estimated motion it perceives and the
// planner's map-only service integrates the region and gives the agent its map back (what
// central_planner --map-only and robot_agent --backend replay do over DDS).
ReplayRun Replay(std::size_t frames, bool matching, double noise_scale, std::uint64_t seed = 3,
                 double spacing_m = 1.0) {
  const config::SensorConfig sensors;
  auto log = Frames(frames);
  const geometry::Pose2 start = log.front().reference;
  AgentServiceOptions options;
  options.pipeline.matching_enabled = matching;
  AgentService agent(std::make_unique<ReplayBackend>(std::move(log), sensors.laser.range_max,
                                                     sensors.odometry, noise_scale, seed),
                     sensors, options, start);
  planner::PlannerServiceOptions planner_options;
  planner_options.map_only = true;
  planner_options.exploration.strategy = planner::Strategy::kPaperPredicted;
  planner::PlannerService planner(planner_options);
  geometry::Pose2 last = agent.estimate();
  const auto sense = [&] {
    planner.OnRegion(agent.Perceive());
    planner.OnState(agent.State());
    agent.TakeMap(planner.MapMessage(0.0));
    last = agent.estimate();
  };
  sense();
  ReplayRun run;
  while (agent.mode() != messages::RobotMode::kDone && run.steps < 10 * frames) {
    agent.FollowRobot();
    if ((agent.estimate().Translation() - last.Translation()).norm() >= spacing_m) sense();
    ++run.steps;
    const double error = (agent.estimate().Translation() - agent.truth()->Translation()).norm();
    run.worst_error_m = std::max(run.worst_error_m, error);
    run.final_error_m = error;
  }
  run.distance_m = agent.distance_m();
  run.mode = agent.mode();
  return run;
}

TEST(ReplayAgent, WalksTheWholeLogAndEndsDone) {
  const ReplayRun run = Replay(60, true, 0.0);
  EXPECT_EQ(run.mode, messages::RobotMode::kDone);
  EXPECT_EQ(run.steps, 60u);  // 59 motions, then the step that finds the log exhausted
  EXPECT_GT(run.distance_m, 1.0);
  // Measured 0.30 m (13 Dec 2026): matching against the map slides a few centimetres along
  // corridors per accepted match (docs/measurements.md, "Replaying a real log"); without the
  // map it is 1.13 m.
  EXPECT_LT(run.worst_error_m, 0.4) << "perfect odometry: matching must stay near the log";
}

// The median final error over odometry noise seeds 1-8: one seed says little, since the map
// drifts along the corridors (no loop closure) and that drift depends on the noise drawn.
double MedianFinalError(std::size_t frames, bool matching) {
  std::vector<double> errors;
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
    errors.push_back(Replay(frames, matching, 1.0, seed).final_error_m);
  std::sort(errors.begin(), errors.end());
  return 0.5 * (errors[3] + errors[4]);
}

TEST(ReplayAgent, MatchingKeepsTheEstimateOnTheLoggedPoseUnderOdometryNoise) {
  // Pioneer-class noise (config/sensors/default.yaml) on the first 150 frames of ACES.
  // Measured (20 Dec 2026): with matching 0.77-1.83 m over the 8 seeds, median 1.45 m;
  // dead-reckoned median 11.3 m. Accepting corrections down to confidence 0.1
  // (PerceptionPipelineOptions::min_correction_confidence) raises the median to 1.81 m
  // (docs/benchmark.md, problem 1).
  const double matched = MedianFinalError(150, true);
  const double dead_reckoned = MedianFinalError(150, false);
  EXPECT_LT(matched, 1.6) << "median final error with matching, m";
  EXPECT_GT(dead_reckoned, 5.0 * matched)
      << "dead-reckoned median " << dead_reckoned << " m: the noise must matter, or this test shows nothing";
}

TEST(ReplayAgent, RefusesGoalsAndBadLogs) {
  const config::SensorConfig sensors;
  auto log = Frames(5);
  const geometry::Pose2 start = log.front().reference;
  AgentService agent(std::make_unique<ReplayBackend>(std::move(log), 8.0, sensors.odometry, 1.0, 1),
                     sensors, AgentServiceOptions{}, start);
  messages::GoalAssignment goal;
  goal.robot_id = 1;
  goal.goal_id = 1;
  goal.goal = {1.0, 1.0, 0.0};
  EXPECT_FALSE(agent.Start(goal)) << "a robot that drives itself takes no goal";
  EXPECT_THROW(ReplayBackend({}, 8.0, sensors.odometry, 1.0, 1), std::invalid_argument);
  std::vector<ReplayFrame> no_beams(1);
  EXPECT_THROW(ReplayBackend(no_beams, 8.0, sensors.odometry, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(ReplayBackend(Frames(2), 8.0, sensors.odometry, -1.0, 1), std::invalid_argument);
}

TEST(ReplayAgent, ReadingsBeyondTheConfiguredRangeAreNoReturn) {
  const config::SensorConfig sensors;
  ReplayBackend backend(Frames(1), 4.0, sensors.odometry, 0.0, 1);
  const perception::LaserScan scan = backend.Perceive().scan;
  EXPECT_EQ(scan.range_max, 4.0);
  for (std::size_t i = 0; i < scan.size(); ++i) EXPECT_LE(scan.ranges[i], 4.0) << i;
}

}  // namespace
}  // namespace fleetmap::agent
