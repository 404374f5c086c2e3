// Localisation under odometry noise (issue 3): on the two-room world with the sensor file's
// documented odometry noise and scan matching on (against the map and recent scans, during
// motion too), the walls are mapped within 5 cm and the run ends OK; with matching off the
// same runs are far worse. Also the belief's covariance follows the odometry model.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "shared/config/sensor_config.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/world/load_world.hpp"

namespace fleetmap::exploration {
namespace {

const std::string kSource = FLEETMAP_SOURCE_DIR;

config::SensorConfig Sensors() {
  return config::LoadSensorConfig(kSource + "/config/sensors/default.yaml");
}

RunMetrics RunTwoRooms(std::uint64_t seed, bool matching) {
  ExplorationOptions o;
  o.strategy = planner::Strategy::kPaperPredicted;
  o.seed = seed;
  o.odometry_noise = true;
  o.odometry_noise_scale = 1.0;  // the documented level (config/sensors/default.yaml)
  o.matching_enabled = matching;
  o.max_steps = 150;
  ExplorationRun run(world::LoadWorld(kSource + "/config/worlds/two_rooms.yaml"), Sensors(), o);
  run.Run();
  const RunMetrics m = ComputeMetrics(run);
  std::cout << "two_rooms seed " << seed << " matching " << (matching ? "on" : "off") << ": "
            << m.outcome << " coverage " << m.coverage << " wall error " << m.wall_error_m
            << " m, localisation " << m.localization_error_m << " m, IoU " << m.map_iou
            << ", motion matches " << run.belief().motion_matches_accepted() << "/"
            << run.belief().motion_matches_attempted() << "\n";
  if (matching) {
    EXPECT_GT(run.belief().motion_matches_accepted(), 0u);
    EXPECT_EQ(run.safety().wall_crossings, 0u);
  }
  return m;
}

TEST(LocalisationRun, TwoRoomsWithDocumentedOdometryNoiseMapsWallsWithin5cm) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const RunMetrics m = RunTwoRooms(seed, true);
    EXPECT_EQ(m.outcome, "OK") << "seed " << seed << ": " << m.reason;
    EXPECT_GE(m.coverage, 0.95) << "seed " << seed;
    EXPECT_LT(m.wall_error_m, 0.05) << "seed " << seed;
    EXPECT_LT(m.localization_error_m, 0.05) << "seed " << seed;
    EXPECT_GT(m.map_iou, 0.9) << "seed " << seed;
  }
}

// Each seed's dead-reckoned run is at least three times worse than its matched run; in
// absolute terms the median over the seeds, because one dead-reckoned trajectory can be lucky
// (seed 2: 4.3 cm of wall error, against 0.4 cm matched).
TEST(LocalisationRun, MatchingOffIsWorse) {
  std::vector<double> off_wall_errors;
  for (std::uint64_t seed : {1, 2, 3}) {
    const RunMetrics on = RunTwoRooms(seed, true);
    const RunMetrics off = RunTwoRooms(seed, false);
    off_wall_errors.push_back(off.wall_error_m);
    EXPECT_GT(off.wall_error_m, 3.0 * on.wall_error_m) << "seed " << seed;
    EXPECT_GT(off.localization_error_m, 3.0 * on.localization_error_m) << "seed " << seed;
  }
  std::sort(off_wall_errors.begin(), off_wall_errors.end());
  EXPECT_GT(off_wall_errors[1], 0.05);
}

TEST(LocalisationRun, BeliefCovarianceFollowsTheOdometryModel) {
  const config::SensorConfig sensors = Sensors();
  RobotBelief belief(1, sensors, {}, {}, {0.0, 0.0, 0.0});
  sim::OdometryReading straight;
  straight.motion.trans = 1.0;
  straight.increment = straight.motion.AsPose();
  belief.ApplyOdometry(straight);
  const auto& c = belief.estimate_with_covariance().covariance;
  const sim::OdometryOptions& a = sensors.odometry;
  EXPECT_NEAR(c[0], a.alpha3, 1e-12);        // along the motion: the translation noise
  EXPECT_NEAR(c[4], a.alpha2, 1e-12);        // across it: the first rotation's error, 1 m lever
  EXPECT_NEAR(c[8], 2.0 * a.alpha2, 1e-12);  // heading: both rotations' errors
  // A second metre carries the heading uncertainty into the lateral position:
  // var y' = var y + 2 cov(y, theta) + var theta + alpha2 = (1 + 2 + 2 + 1) alpha2.
  belief.ApplyOdometry(straight);
  EXPECT_NEAR(c[4], 6.0 * a.alpha2, 1e-12);
  EXPECT_NEAR(belief.estimate().x, 2.0, 1e-12);
}

}  // namespace
}  // namespace fleetmap::exploration
