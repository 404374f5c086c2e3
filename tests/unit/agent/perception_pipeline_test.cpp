#include "robot_agent/core/perception_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shared/common/rng.hpp"
#include "shared/io/carmen_log.hpp"

namespace fleetmap::agent {
namespace {

const std::string kLog = std::string(FLEETMAP_TEST_DATA_DIR) + "/laser/intel-corrected.log.gz";

messages::PoseWithCovariance WithCovariance(const geometry::Pose2& pose) {
  messages::PoseWithCovariance out;
  out.pose = pose;
  out.covariance = {0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.01};
  return out;
}

double Distance(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// The agent integrates odometry from its last corrected pose; the odometry increment is the
// logged (true) motion plus noise. Matching must bring the estimated motion back to the truth.
TEST(PerceptionPipelineTest, MatchingCorrectsNoisyOdometryOnRealScans) {
  io::CarmenReadOptions read;
  read.max_scans = 150;
  const auto scans = io::ReadCarmenLog(kLog, read);
  PerceptionPipeline pipeline(7);
  Rng rng = MakeRng(42);
  std::uniform_real_distribution<double> shift(-0.1, 0.1), turn(-0.05, 0.05);
  std::vector<double> before, after;
  std::size_t accepted = 0;
  geometry::Pose2 last = scans[0].pose;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    geometry::Pose2 guess = scans[0].pose;
    geometry::Pose2 truth_step;
    if (i > 0) {
      truth_step = geometry::Between(scans[i - 1].pose, scans[i].pose);
      const geometry::Pose2 noisy{truth_step.x + shift(rng), truth_step.y + shift(rng),
                                  truth_step.theta + turn(rng)};
      guess = last.Compose(noisy);
    }
    const auto r = pipeline.Process(scans[i].scan, WithCovariance(guess));
    EXPECT_EQ(r.region.sequence, i);
    EXPECT_EQ(r.region.robot_id, 7u);
    if (r.local.status == perception::RegionStatus::kOk) {
      EXPECT_EQ(geometry::Validate(r.region.region), geometry::PolygonCheck::kOk) << "scan " << i;
    }
    if (i > 0) {
      const geometry::Pose2 est_step = geometry::Between(last, r.region.pose.pose);
      const geometry::Pose2 odo_step = geometry::Between(last, guess);
      before.push_back(Distance(odo_step, truth_step));
      after.push_back(Distance(est_step, truth_step));
      accepted += r.match_accepted;
    }
    last = r.region.pose.pose;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_GT(accepted, before.size() * 8 / 10);
  EXPECT_GT(median(before), 0.05);
  // The reference is the logged SLAM-corrected trajectory, itself a few cm off (Kuemmerle et
  // al. 2009); the matcher alone reaches a 2.3 cm median on Intel pairs (fleetmap scan).
  EXPECT_LT(median(after), 0.03) << "median step error before matching " << median(before);
}

TEST(PerceptionPipelineTest, WithoutMatchingKeepsOdometryAndItsCovariance) {
  io::CarmenReadOptions read;
  read.max_scans = 3;
  const auto scans = io::ReadCarmenLog(kLog, read);
  const geometry::Pose2 guess{scans[1].pose.x + 0.2, scans[1].pose.y, scans[1].pose.theta};
  const auto second_region = [&](double unmatched_variance) {
    PerceptionPipelineOptions options;
    options.matching_enabled = false;
    options.unmatched_variance = unmatched_variance;
    PerceptionPipeline pipeline(1, options);
    pipeline.Process(scans[0].scan, WithCovariance(scans[0].pose));
    return pipeline.Process(scans[1].scan, WithCovariance(guess));
  };
  const auto kept = second_region(PerceptionPipelineOptions{}.unmatched_variance);
  EXPECT_FALSE(kept.match_attempted);
  EXPECT_DOUBLE_EQ(kept.region.pose.pose.x, guess.x);
  // By default the odometry model alone grows the covariance (the estimate's, kept).
  EXPECT_DOUBLE_EQ(kept.region.pose.covariance[0], WithCovariance(guess).covariance[0]);
  const auto grown = second_region(0.02);
  EXPECT_DOUBLE_EQ(grown.region.pose.pose.x, guess.x);
  EXPECT_NEAR(grown.region.pose.covariance[0], WithCovariance(guess).covariance[0] + 0.02, 1e-12);
}

TEST(PerceptionPipelineTest, RegionIsLocalPolygonPlacedAtPoseAndLandmarksArePlaced) {
  perception::LaserScan scan;
  scan.angle_min = -M_PI / 2;
  scan.angle_increment = M_PI / 180;
  scan.range_max = 8.0;
  for (int i = 0; i <= 180; ++i) {
    const double a = scan.angle_min + scan.angle_increment * i;
    scan.ranges.push_back(std::min(8.0, 2.0 / std::max(1e-9, std::cos(a))));  // wall at x = 2
  }
  PerceptionPipeline pipeline(3);
  messages::LandmarkObservation seen;
  seen.class_name = "poster";
  seen.range_m = 2.0;
  seen.bearing_rad = M_PI / 2;
  const geometry::Pose2 pose{10.0, 5.0, M_PI / 2};
  const auto r = pipeline.Process(scan, WithCovariance(pose), {seen});
  ASSERT_EQ(r.local.status, perception::RegionStatus::kOk);
  ASSERT_EQ(r.region.region.outer.vertices.size(), r.local.polygon.outer.vertices.size());
  const auto expected = pose.Transform(r.local.polygon.outer.vertices[1]);
  EXPECT_NEAR((r.region.region.outer.vertices[1] - expected).norm(), 0.0, 1e-9);
  ASSERT_EQ(r.region.landmarks.size(), 1u);
  EXPECT_NEAR(r.region.landmarks[0].position.x(), 8.0, 1e-9);  // heading + 90 deg = -x
  EXPECT_NEAR(r.region.landmarks[0].position.y(), 5.0, 1e-9);
}

}  // namespace
}  // namespace fleetmap::agent
