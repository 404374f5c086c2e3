#include "shared/sim/camera_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tests/unit/sim/test_worlds.hpp"

namespace fleetmap::sim {
namespace {

using geometry::Pose2;
using geometry::Vec2;
constexpr double kPi = std::numbers::pi;

// An 8 m room; a wall x = 4 from the south up to y = 5; two posters and a column.
world::World Gallery() {
  world::World w = testing::SquareRoom(8.0);
  w.obstacles.push_back(testing::WallBox({4, 0}, {4, 5}, 0.1));
  w.obstacles.push_back({{{5.85, 5.85}, {6.15, 5.85}, {6.15, 6.15}, {5.85, 6.15}}, {}});
  w.landmarks.push_back({1, "poster", {2.0, 8.0, -kPi / 2}, 0.6, {1.4, 0.7, 0.6}});
  w.landmarks.push_back({2, "column", {6.0, 6.0, 0.0}, 0.3, {8.0, 0.5, 0.1}});
  w.landmarks.push_back({3, "poster", {3.95, 2.5, kPi}, 0.6, {1.4, 0.7, 0.6}});
  return w;
}

CameraOptions Exact() {
  CameraOptions o;
  o.feature_noise_sigma = 0.0;
  o.bearing_noise_sigma_rad = 0.0;
  o.size_noise_sigma_px = 0.0;
  return o;
}

std::vector<std::uint32_t> Ids(const std::vector<perception::LandmarkDetection>& d) {
  std::vector<std::uint32_t> ids;
  for (const auto& x : d) ids.push_back(x.landmark_id);
  return ids;
}

class CameraSimulatorTest : public ::testing::Test {
 protected:
  world::World world_ = Gallery();
  LaserSimulator laser_{world_, LaserSimOptions{}};
  Rng rng_ = MakeRng(17);
};

TEST_F(CameraSimulatorTest, PinholeSizeAndBearingOfAVisiblePoster) {
  const CameraSimulator camera(world_, laser_, Exact());
  const auto seen = camera.Detect({2.0, 5.0, kPi / 2}, rng_);
  ASSERT_EQ(Ids(seen), std::vector<std::uint32_t>{1});
  EXPECT_NEAR(seen[0].size_px, 500.0 * 0.6 / 3.0, 1e-9);
  EXPECT_NEAR(seen[0].bearing_rad, 0.0, 1e-12);
  EXPECT_EQ(seen[0].features, (std::vector<double>{1.4, 0.7, 0.6}));
  // Perception recovers the range from the known size.
  EXPECT_NEAR(500.0 * 0.6 / seen[0].size_px, 3.0, 1e-9);
}

TEST_F(CameraSimulatorTest, FieldOfViewAndRangeLimitTheDetections) {
  const CameraSimulator camera(world_, laser_, Exact());
  // Facing east the poster is 90 degrees to the left; only the column (14 deg) is in view.
  EXPECT_EQ(Ids(camera.Detect({2.0, 5.0, 0.0}, rng_)), std::vector<std::uint32_t>{2});
  EXPECT_EQ(Ids(camera.Detect({2.0, 5.0, kPi / 2 - 0.5}, rng_)).size(), 1u);  // 29 deg: inside
  EXPECT_TRUE(camera.Detect({2.0, 5.0, kPi / 2 - 0.55}, rng_).empty());   // 31.5 deg: outside
  EXPECT_TRUE(camera.Detect({2.0, 1.5, kPi / 2}, rng_).empty());          // 6.5 m: too far
}

TEST_F(CameraSimulatorTest, WallsOccludeButAPosterIsSeenFromItsOwnSide) {
  const CameraSimulator camera(world_, laser_, Exact());
  EXPECT_EQ(Ids(camera.Detect({2.0, 2.5, 0.0}, rng_)), std::vector<std::uint32_t>{3});
  EXPECT_TRUE(camera.Detect({6.0, 2.5, kPi}, rng_).empty());  // behind the wall it hangs on
}

TEST_F(CameraSimulatorTest, SolidColumnsAreSeenDespiteTheirOwnFootprint) {
  EXPECT_EQ(Ids(CameraSimulator(world_, laser_, Exact()).Detect({6.0, 3.0, kPi / 2}, rng_)),
            std::vector<std::uint32_t>{2});
  CameraOptions flat = Exact();
  flat.solid_classes.clear();
  EXPECT_TRUE(CameraSimulator(world_, laser_, flat).Detect({6.0, 3.0, kPi / 2}, rng_).empty());
}

TEST_F(CameraSimulatorTest, NoiseHasTheConfiguredSpread) {
  CameraOptions o;
  o.feature_noise_sigma = 0.1;
  o.bearing_noise_sigma_rad = 0.02;
  const CameraSimulator camera(world_, laser_, o);
  double sum = 0, sum2 = 0, bsum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto seen = camera.Detect({2.0, 5.0, kPi / 2}, rng_);
    ASSERT_EQ(seen.size(), 1u);
    const double e = seen[0].features[1] - 0.7;
    sum += e, sum2 += e * e, bsum2 += seen[0].bearing_rad * seen[0].bearing_rad;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.1 * 5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(std::sqrt(bsum2 / n), 0.02, 0.02 * 5 / std::sqrt(2.0 * n));
}

TEST_F(CameraSimulatorTest, ClassMeanFillsMissingFeaturesAndDetectionsClassify) {
  world_.landmarks[0].features.clear();
  perception::LandmarkClass poster{"poster", 0.6, Eigen::Vector3d(1.4, 0.7, 0.6),
                                   Eigen::Matrix3d::Identity() * 0.01, 1.0};
  perception::LandmarkClass column{"column", 0.3, Eigen::Vector3d(8.0, 0.5, 0.1),
                                   Eigen::Matrix3d::Identity() * 0.04, 1.0};
  const CameraSimulator camera(world_, laser_, CameraOptions{}, {poster, column});
  const perception::LandmarkClassifier classifier({poster, column});
  const Pose2 pose{2.0, 5.0, kPi / 2};
  const auto seen = camera.Detect(pose, rng_);
  ASSERT_EQ(seen.size(), 1u);
  ASSERT_EQ(seen[0].features.size(), 3u);
  const perception::ObservationResult r = perception::MakeObservation(classifier, seen[0], pose, 500.0);
  ASSERT_TRUE(r.observation.has_value());
  EXPECT_EQ(r.observation->class_name, "poster");
  EXPECT_EQ(r.observation->landmark_id, 1u);
  EXPECT_LT((r.observation->position - Vec2(2.0, 8.0)).norm(), 0.1);
}

TEST_F(CameraSimulatorTest, BadInputThrows) {
  CameraOptions o;
  o.focal_px = 0.0;
  EXPECT_THROW(CameraSimulator(world_, laser_, o), std::invalid_argument);
  o = {};
  o.field_of_view_rad = -1.0;
  EXPECT_THROW(CameraSimulator(world_, laser_, o), std::invalid_argument);
  const CameraSimulator camera(world_, laser_);
  EXPECT_THROW(camera.Detect({NAN, 0, 0}, rng_), std::invalid_argument);
  world_.landmarks[0].size_m = 0.0;
  EXPECT_THROW(CameraSimulator(world_, laser_), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::sim
