// The planner service and agent services wired in one process (the in-memory bus of
// ARCHITECTURE.md): several simulated robots explore a world to the end under the multi-robot
// rule of paper section 4, with one robot moving at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <set>

#include "central_planner/service/fleet_assignment.hpp"
#include "central_planner/service/planner_service.hpp"
#include "robot_agent/service/agent_service.hpp"
#include "robot_agent/service/sim_backend.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace fleetmap::planner {
namespace {

struct FleetResult {
  exploration::Outcome outcome = exploration::Outcome::kRunning;
  std::string reason;
  double coverage = 0.0;
  std::size_t decisions = 0;
  std::set<std::uint32_t> movers;
  std::size_t own_region_decisions = 0;
  std::size_t wall_crossings = 0;
  std::size_t violations = 0;
  double worst_sensing_error_m = 0.0;  // largest |estimate - truth| at a sensing operation
};

// Every agent takes the planner's map as its matching model (what AgentNode does on DDS).
void ShareMap(const PlannerService& planner,
              std::map<std::uint32_t, std::unique_ptr<agent::AgentService>>& agents) {
  const messages::MapUpdate map = planner.MapMessage(0.0);
  for (auto& [id, a] : agents) a->TakeMap(map);
}

FleetResult RunFleet(const std::string& world_file, std::size_t robots, std::uint64_t seed,
                     double odometry_noise_scale = 0.0) {
  const world::World world = world::LoadWorld(world_file);
  const config::SensorConfig sensors;
  PlannerServiceOptions options;
  options.exploration.strategy = Strategy::kPaperPredicted;
  options.exploration.seed = seed;
  options.exploration.selection.select.sensor.max_range_m = sensors.laser.range_max;
  options.exploration.selection.select.sensor.fov_rad = sensors.laser.field_of_view_rad;
  options.expected_robots = robots;
  PlannerService planner(options);
  const auto starts = world::PickStartPoses(world, robots, 0.25, seed);
  EXPECT_EQ(starts.size(), robots);
  std::map<std::uint32_t, std::unique_ptr<agent::AgentService>> agents;
  for (std::uint32_t id = 1; id <= starts.size(); ++id) {
    agent::AgentServiceOptions a;
    a.robot_id = id;
    auto backend = std::make_unique<agent::SimBackend>(world, sensors, starts[id - 1],
                                                       seed * 100 + id, odometry_noise_scale);
    agents[id] = std::make_unique<agent::AgentService>(std::move(backend), sensors, a,
                                                       starts[id - 1]);
    planner.OnRegion(agents[id]->Perceive());
    planner.OnState(agents[id]->State());
  }
  ShareMap(planner, agents);
  FleetResult out;
  while (planner.outcome() == exploration::Outcome::kRunning && out.decisions < 200) {
    const auto goal = planner.Decide();
    if (!goal) break;
    ++out.decisions;
    out.movers.insert(goal->robot_id);
    agent::AgentService& robot = *agents.at(goal->robot_id);
    EXPECT_TRUE(robot.Start(*goal));
    while (robot.moving()) robot.Step();
    planner.OnRegion(robot.Perceive());
    planner.OnState(robot.State());
    ShareMap(planner, agents);
  }
  for (const DecisionRecord& d : planner.decisions()) out.own_region_decisions += d.own_region;
  for (const auto& [id, a] : agents) {
    out.wall_crossings += a->backend().WallCrossings();
    for (const agent::AgentSensing& s : a->sensing())
      out.worst_sensing_error_m = std::max(
          out.worst_sensing_error_m, (s.estimate.Translation() - s.truth->Translation()).norm());
  }
  out.outcome = planner.outcome();
  out.reason = planner.reason();
  out.violations = planner.safe_region_violations();
  const auto reachable = world::ReachableFreeSpace(world, starts, 0.25);
  out.coverage = exploration::Coverage(planner.map().union_map().Explored(), reachable,
                                       geometry::Area(reachable));
  return out;
}

TEST(FleetRun, ThreeRobotsExploreTwoRoomsToTheEnd) {
  const FleetResult r =
      RunFleet(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml", 3, 5);
  EXPECT_EQ(r.outcome, exploration::Outcome::kOk) << r.reason;
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_GE(r.movers.size(), 2u) << "the work should be shared";
  EXPECT_GT(r.own_region_decisions, 0u) << "the own-region priority should apply";
  EXPECT_EQ(r.wall_crossings, 0u);
  EXPECT_EQ(r.violations, 0u);
}

// Pioneer-class odometry noise (config/sensors/default.yaml's alphas): the agents stay
// localised by matching against the shared map, and the run still ends OK. Without matching
// the same noise leaves the estimate decimetres off (docs/measurements.md).
TEST(FleetRun, ThreeRobotsWithOdometryNoiseStayLocalisedOnTheSharedMap) {
  const FleetResult r =
      RunFleet(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml", 3, 5, 1.0);
  EXPECT_EQ(r.outcome, exploration::Outcome::kOk) << r.reason;
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_EQ(r.wall_crossings, 0u);
  EXPECT_LT(r.worst_sensing_error_m, 0.05);
}

// Issue 5, robot loss: the lost mover's move ends, the next goal goes to another robot, the
// lost robot's regions stay in the map, and its next state brings it back.
TEST(PlannerService, ALostRobotsMoveIsCancelledAndAnotherRobotTakesOver) {
  const world::World world =
      world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml");
  const config::SensorConfig sensors;
  PlannerServiceOptions options;
  options.exploration.strategy = Strategy::kPaperPredicted;
  options.expected_robots = 2;
  PlannerService planner(options);
  const auto starts = world::PickStartPoses(world, 2, 0.25, 3);
  ASSERT_EQ(starts.size(), 2u);
  std::map<std::uint32_t, std::unique_ptr<agent::AgentService>> agents;
  for (std::uint32_t id = 1; id <= 2; ++id) {
    agent::AgentServiceOptions a;
    a.robot_id = id;
    agents[id] = std::make_unique<agent::AgentService>(
        std::make_unique<agent::SimBackend>(world, sensors, starts[id - 1], id, 0.0), sensors, a,
        starts[id - 1]);
    planner.OnRegion(agents[id]->Perceive());
    planner.OnState(agents[id]->State());
  }
  const auto first = planner.Decide();
  ASSERT_TRUE(first.has_value());
  const double area = planner.map().union_map().ExploredArea();
  planner.OnRobotLost(first->robot_id);
  EXPECT_FALSE(planner.moving_robot().has_value()) << "the lost robot's move must end";
  EXPECT_FALSE(planner.robots().at(first->robot_id).Active());
  EXPECT_EQ(planner.map().union_map().ExploredArea(), area) << "its regions stay in the map";
  const auto second = planner.Decide();
  ASSERT_TRUE(second.has_value()) << planner.reason();
  EXPECT_NE(second->robot_id, first->robot_id) << "another robot takes over";
  planner.OnState(agents[first->robot_id]->State());
  EXPECT_TRUE(planner.robots().at(first->robot_id).Active()) << "its state brings it back";
  EXPECT_EQ(planner.robots_lost(), 1u);
  EXPECT_EQ(planner.robots_returned(), 1u);
  planner.OnRobotLost(99);  // unknown: ignored
  EXPECT_EQ(planner.robots_lost(), 1u);
}

TEST(FleetRun, SameSeedSameRun) {
  const std::string w = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml";
  const FleetResult a = RunFleet(w, 2, 9);
  const FleetResult b = RunFleet(w, 2, 9);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_DOUBLE_EQ(a.coverage, b.coverage);
}

TEST(FleetAssignment, OwnEdgesAreThoseOnTheRobotsRegionBorder) {
  geometry::LabelledPolygon region;
  region.outer.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  region.outer.kinds.assign(4, geometry::EdgeKind::kFree);
  map::FreeEdge on, off;
  on.id = 1;
  on.chain = {{4, 1}, {4, 3}};
  on.length_m = 2.0;
  off.id = 2;
  off.chain = {{8, 1}, {8, 3}};
  off.length_m = 2.0;
  const auto own = OwnEdges({on, off}, region, 0.05);
  ASSERT_EQ(own.size(), 1u);
  EXPECT_EQ(own.front().id, 1u);
}

// KTH 50057024 at the in-process run's start of seed 2 (exploration_run_test.cpp): 0.3 m from
// a wall's end, facing it, outside the C_r- of its own first region. The planner sends it a
// goal where it stands, turned by pi (it ended NOK "C_r- empty" or OK at 0.49 % before), and
// only once at that position.
TEST(PlannerService, ARobotStuckAtItsStartIsSentToTurnAround) {
  const world::World world = world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) +
                                              "/config/worlds/kth/50057024.world");
  const config::SensorConfig sensors;
  exploration::ExplorationOptions eo;
  eo.seed = 2;
  const geometry::Pose2 start = exploration::ExplorationRun(world, sensors, eo)
                                    .true_trajectory().front();
  PlannerServiceOptions options;
  options.exploration.strategy = Strategy::kPaperPredicted;
  options.exploration.selection.select.sensor.max_range_m = sensors.laser.range_max;
  options.exploration.selection.select.sensor.fov_rad = sensors.laser.field_of_view_rad;
  PlannerService planner(options);
  agent::AgentServiceOptions a;
  a.robot_id = 1;
  agent::AgentService robot(std::make_unique<agent::SimBackend>(world, sensors, start, 1, 0.0),
                            sensors, a, start);
  const messages::VisibilityRegion first = robot.Perceive();
  planner.OnRegion(first);
  planner.OnState(robot.State());
  options.exploration.strict_novalid = true;  // the paper's NOK at the first NOVALID: no recovery
  PlannerService strict(options);
  strict.OnRegion(first);
  strict.OnState(robot.State());
  EXPECT_FALSE(strict.Decide().has_value());
  EXPECT_EQ(strict.outcome(), exploration::Outcome::kNok);
  const auto turn = planner.Decide();
  ASSERT_TRUE(turn.has_value()) << planner.reason();
  EXPECT_EQ(planner.decisions().back().selection, "turn around");
  EXPECT_EQ(turn->kind, messages::GoalKind::kExplore);
  ASSERT_EQ(turn->path.size(), 1u);
  EXPECT_NEAR((turn->path.front() - start.Translation()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(geometry::NormalizeAngle(turn->goal.theta - start.theta)), std::numbers::pi,
              1e-9);
  const double before = planner.map().union_map().ExploredArea();
  EXPECT_TRUE(robot.Start(*turn));
  while (robot.moving()) robot.Step();
  planner.OnRegion(robot.Perceive());
  planner.OnState(robot.State());
  EXPECT_GT(planner.map().union_map().ExploredArea(), 2.0 * before);
  const auto next = planner.Decide();
  ASSERT_TRUE(next.has_value()) << planner.reason();
  EXPECT_NE(planner.decisions().back().selection, "turn around");
  EXPECT_GT(next->path.size(), 1u);
}

TEST(PlannerService, WaitsForEveryExpectedRobotAndRefusesGlimpse) {
  PlannerServiceOptions o;
  o.exploration.strategy = Strategy::kPaperPredicted;
  o.expected_robots = 2;
  PlannerService planner(o);
  EXPECT_FALSE(planner.Decide().has_value());
  EXPECT_EQ(planner.outcome(), exploration::Outcome::kRunning);
  o.exploration.strategy = Strategy::kPaperGlimpse;
  EXPECT_THROW(PlannerService{o}, std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
