#include "shared/sim/laser_simulator.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tests/unit/sim/test_worlds.hpp"

namespace fleetmap::sim {
namespace {

using geometry::Pose2;
using geometry::Vec2;
using testing::BruteForceCast;
constexpr double kPi = std::numbers::pi;

LaserSimOptions NoiseFree() {
  LaserSimOptions o;
  o.range_noise_sigma_m = 0.0;
  return o;
}

TEST(LaserSimulatorTest, GridEqualsBruteForceOnRandomFloor) {
  const world::World w = testing::RandomFloor(6, 8, 7);
  const auto segments = w.Segments();
  const LaserSimulator laser(w, NoiseFree());
  Rng rng = MakeRng(11);
  std::uniform_real_distribution<double> ux(w.bounds.min.x() - 2, w.bounds.max.x() + 2);
  std::uniform_real_distribution<double> uy(w.bounds.min.y() - 2, w.bounds.max.y() + 2);
  std::uniform_real_distribution<double> ua(-kPi, kPi);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 o(ux(rng), uy(rng));
    const double a = ua(rng), max_range = (i % 2 == 0) ? 8.0 : 60.0;
    const double expected = BruteForceCast(segments, o, a, max_range);
    ASSERT_EQ(laser.CastRay(o, a, max_range), expected) << "ray " << i;
    hits += expected < max_range;
  }
  EXPECT_GT(hits, 10000);  // the comparison is not vacuous
}

TEST(LaserSimulatorTest, GridEqualsBruteForceForRaysAimedAtWallCorners) {
  const world::World w = testing::RandomFloor(4, 4, 3);
  const auto segments = w.Segments();
  // A cell size of 1 m puts many wall corners on cell borders and grid vertices.
  LaserSimOptions options = NoiseFree();
  options.grid_cell_m = 0.5;
  const LaserSimulator laser(w, options);
  Rng rng = MakeRng(5);
  std::uniform_real_distribution<double> ux(w.bounds.min.x(), w.bounds.max.x());
  std::uniform_real_distribution<double> uy(w.bounds.min.y(), w.bounds.max.y());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Vec2 o(ux(rng), uy(rng));
    const Vec2 target = segments[i].a;
    const double a = std::atan2(target.y() - o.y(), target.x() - o.x());
    ASSERT_EQ(laser.CastRay(o, a, 50.0), BruteForceCast(segments, o, a, 50.0)) << i;
    // Axis-aligned rays from a corner run along walls and cell borders.
    for (const double axis : {0.0, kPi / 2, kPi, -kPi / 2})
      ASSERT_EQ(laser.CastRay(target, axis, 50.0), BruteForceCast(segments, target, axis, 50.0));
  }
}

TEST(LaserSimulatorTest, SquareRoomDistancesFromTheCentre) {
  const LaserSimulator laser(testing::SquareRoom(4.0), NoiseFree());
  const Vec2 c(2.0, 2.0);
  EXPECT_NEAR(laser.CastRay(c, 0.0, 8.0), 2.0, 1e-12);
  EXPECT_NEAR(laser.CastRay(c, kPi / 2, 8.0), 2.0, 1e-12);
  EXPECT_NEAR(laser.CastRay(c, -kPi, 8.0), 2.0, 1e-12);
  EXPECT_NEAR(laser.CastRay(c, kPi / 4, 8.0), 2.0 * std::sqrt(2.0), 1e-9);  // into the corner
  EXPECT_NEAR(laser.CastRay(c, kPi / 6, 8.0), 2.0 / std::cos(kPi / 6), 1e-9);
  EXPECT_EQ(laser.CastRay(c, 0.0, 1.5), 1.5);  // nothing within range
}

TEST(LaserSimulatorTest, RobotAtAJunctionSeesDownEveryCorridor) {
  // A T-junction: a corridor along x (y in [0, 2]) with a branch going up at x in [4, 6].
  world::World w;
  const double t = 0.1;
  w.obstacles.push_back(testing::WallBox({0, 0}, {10, 0}, t));   // south wall
  w.obstacles.push_back(testing::WallBox({0, 2}, {4, 2}, t));    // north wall, west part
  w.obstacles.push_back(testing::WallBox({6, 2}, {10, 2}, t));   // north wall, east part
  w.obstacles.push_back(testing::WallBox({4, 2}, {4, 9}, t));    // branch, west side
  w.obstacles.push_back(testing::WallBox({6, 2}, {6, 9}, t));    // branch, east side
  w.obstacles.push_back(testing::WallBox({0, 0}, {0, 2}, t));    // west end
  w.obstacles.push_back(testing::WallBox({10, 0}, {10, 2}, t));  // east end
  w.obstacles.push_back(testing::WallBox({4, 9}, {6, 9}, t));    // branch end
  const LaserSimulator laser(w, NoiseFree());
  const Vec2 o(5.0, 1.0);
  EXPECT_NEAR(laser.CastRay(o, 0.0, 30.0), 5.0 - t / 2, 1e-12);
  EXPECT_NEAR(laser.CastRay(o, kPi, 30.0), 5.0 - t / 2, 1e-12);
  EXPECT_NEAR(laser.CastRay(o, kPi / 2, 30.0), 8.0 - t / 2, 1e-12);
  EXPECT_NEAR(laser.CastRay(o, -kPi / 2, 30.0), 1.0 - t / 2, 1e-12);
  // The ray to the inner corner of the junction grazes it and must stop there.
  const Vec2 corner(4.0 + t / 2, 2.0 - t / 2);  // the reflex corner
  const double a = std::atan2(corner.y() - o.y(), corner.x() - o.x());
  const auto segments = w.Segments();
  EXPECT_EQ(laser.CastRay(o, a, 30.0), BruteForceCast(segments, o, a, 30.0));
  EXPECT_LE(laser.CastRay(o, a, 30.0), (corner - o).norm() + 1e-9);
  const perception::LaserScan scan = [&] { Rng rng = MakeRng(1); return laser.Scan({5, 1, 0}, rng, 0); }();
  for (std::size_t i = 0; i < scan.size(); ++i)
    EXPECT_EQ(scan.ranges[i], BruteForceCast(segments, o, scan.Angle(i), 8.0)) << i;
}

TEST(LaserSimulatorTest, RayThroughADoorGapReachesTheNextRoom) {
  // Two rooms split by the wall x = 5 with a door gap y in [2, 2.9].
  world::World w = testing::SquareRoom(10.0);
  w.obstacles.push_back(testing::WallBox({5, 0}, {5, 2}, 0.1));
  w.obstacles.push_back(testing::WallBox({5, 2.9}, {5, 10}, 0.1));
  const LaserSimulator laser(w, NoiseFree());
  EXPECT_NEAR(laser.CastRay({2.0, 2.45}, 0.0, 30.0), 8.0, 1e-12);  // through the gap
  EXPECT_NEAR(laser.CastRay({2.0, 1.0}, 0.0, 30.0), 2.95, 1e-12);  // the wall beside it
  // Just inside the jamb the ray passes; just outside it hits the jamb's end face.
  EXPECT_NEAR(laser.CastRay({2.0, 2.06}, 0.0, 30.0), 8.0, 1e-12);
  EXPECT_NEAR(laser.CastRay({2.0, 2.04}, 0.0, 30.0), 2.95, 1e-12);
}

TEST(LaserSimulatorTest, ScanGeometryFollowsTheOptions) {
  const LaserSimulator laser(testing::SquareRoom(4.0), NoiseFree());
  Rng rng = MakeRng(2);
  const perception::LaserScan scan = laser.Scan({2, 2, 0.3}, rng, 12.5);
  ASSERT_EQ(scan.size(), 181u);
  EXPECT_DOUBLE_EQ(scan.angle_min, -kPi / 2);
  EXPECT_NEAR(scan.Angle(180), kPi / 2, 1e-12);
  EXPECT_EQ(scan.stamp, 12.5);
  EXPECT_NEAR(scan.ranges[90], 2.0 / std::cos(0.3), 1e-9);  // straight ahead
  LaserSimOptions omni = NoiseFree();
  omni.num_beams = 360;
  omni.field_of_view_rad = 2 * kPi;
  const perception::LaserScan full = LaserSimulator(testing::SquareRoom(4.0), omni).Scan({2, 2, 0}, rng, 0);
  EXPECT_NEAR(full.angle_increment, kPi / 180, 1e-15);
  EXPECT_NEAR(full.Angle(359) + full.angle_increment, kPi, 1e-12);  // no duplicate beam
}

TEST(LaserSimulatorTest, NoReturnAndDropoutReadExactlyRangeMax) {
  LaserSimOptions o;
  o.range_max = 3.0;
  const LaserSimulator laser(testing::SquareRoom(10.0), o);
  Rng rng = MakeRng(3);
  const perception::LaserScan scan = laser.Scan({5, 5, 0}, rng, 0);
  for (double r : scan.ranges) EXPECT_EQ(r, 3.0);
  o.range_max = 8.0;
  o.dropout_probability = 1.0;
  for (double r : LaserSimulator(testing::SquareRoom(4.0), o).Scan({2, 2, 0}, rng, 0).ranges)
    EXPECT_EQ(r, 8.0);
}

TEST(LaserSimulatorTest, NoiseHasTheConfiguredSpreadAndIsSeeded) {
  LaserSimOptions o;
  o.range_noise_sigma_m = 0.05;
  o.dropout_probability = 0.25;
  const world::World w = testing::SquareRoom(4.0);
  const LaserSimulator laser(w, o);
  const auto segments = w.Segments();
  Rng rng = MakeRng(4);
  double sum = 0, sum2 = 0;
  int n = 0, dropped = 0, beams = 0;
  for (int k = 0; k < 100; ++k) {
    const perception::LaserScan scan = laser.Scan({2, 2, 0.01 * k}, rng, 0);
    for (std::size_t i = 0; i < scan.size(); ++i, ++beams) {
      if (scan.ranges[i] == o.range_max) { ++dropped; continue; }
      const double e = scan.ranges[i] - BruteForceCast(segments, {2, 2}, 0.01 * k + scan.Angle(i), 8);
      sum += e, sum2 += e * e, ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 0.05 * 0.05);
  EXPECT_NEAR(double(dropped) / beams, 0.25, 0.02);
  Rng a = MakeRng(9), b = MakeRng(9), c = MakeRng(10);
  EXPECT_EQ(laser.Scan({2, 2, 0}, a, 0).ranges, laser.Scan({2, 2, 0}, b, 0).ranges);
  EXPECT_NE(laser.Scan({2, 2, 0}, a, 0).ranges, laser.Scan({2, 2, 0}, c, 0).ranges);
}

TEST(LaserSimulatorTest, ReadingsAreClampedToRangeMin) {
  LaserSimOptions o;
  o.range_min = 0.5;
  o.range_noise_sigma_m = 0.0;
  const LaserSimulator laser(testing::SquareRoom(4.0), o);
  Rng rng = MakeRng(1);
  const perception::LaserScan scan = laser.Scan({0.2, 2, kPi}, rng, 0);  // facing the wall
  EXPECT_EQ(scan.ranges[90], 0.5);
}

TEST(LaserSimulatorTest, BadOptionsAndInputsThrow) {
  const world::World w = testing::SquareRoom(4.0);
  LaserSimOptions o;
  o.num_beams = 1;
  EXPECT_THROW(LaserSimulator(w, o), std::invalid_argument);
  o = {};
  o.field_of_view_rad = 7.0;
  EXPECT_THROW(LaserSimulator(w, o), std::invalid_argument);
  o = {};
  o.dropout_probability = 1.5;
  EXPECT_THROW(LaserSimulator(w, o), std::invalid_argument);
  o = {};
  o.range_noise_sigma_m = -0.1;
  EXPECT_THROW(LaserSimulator(w, o), std::invalid_argument);
  const LaserSimulator laser(w);
  Rng rng = MakeRng(1);
  EXPECT_THROW(laser.Scan({NAN, 0, 0}, rng, 0), std::invalid_argument);
  EXPECT_THROW(laser.CastRay({0, 0}, INFINITY, 1.0), std::invalid_argument);
  EXPECT_THROW(laser.CastRay({0, 0}, 0.0, -1.0), std::invalid_argument);
  world::World bad = w;
  bad.obstacles.push_back({{{0, 0}, {NAN, 1}, {1, 1}}, {}});
  EXPECT_THROW(LaserSimulator(bad, LaserSimOptions{}), std::invalid_argument);
}

TEST(LaserSimulatorTest, EmptyWorldGivesNoReturns) {
  const LaserSimulator laser(world::World{}, LaserSimOptions{});
  Rng rng = MakeRng(1);
  for (double r : laser.Scan({0, 0, 0}, rng, 0).ranges) EXPECT_EQ(r, 8.0);
}

// Reports the ray-casting rate (no time assert); checks the scans against brute force.
TEST(LaserSimulatorTest, ThroughputOnALargeFloor) {
  const world::World w = testing::RandomFloor(20, 24, 21);  // ~100 m x 90 m
  const LaserSimulator laser(w);
  const auto segments = w.Segments();
  Rng rng = MakeRng(8);
  std::uniform_real_distribution<double> ux(1, w.bounds.max.x() - 1), uy(1, w.bounds.max.y() - 1);
  std::vector<Pose2> poses;
  for (int i = 0; i < 2000; ++i) poses.push_back({ux(rng), uy(rng), ux(rng)});
  const auto t0 = std::chrono::steady_clock::now();
  double checksum = 0;
  for (const Pose2& p : poses) checksum += laser.Scan(p, rng, 0).ranges[90];
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rays = 181.0 * double(poses.size());
  std::printf("[ perf ] %zu segments, grid %zux%zu cell %.2f m: %.3g rays/s, %.3g scans/s\n",
              segments.size(), laser.grid().cols(), laser.grid().rows(), laser.grid().cell_size(),
              rays / s, double(poses.size()) / s);
  EXPECT_GT(checksum, 0.0);
  const double a = 0.7;
  EXPECT_EQ(laser.CastRay(poses[0].Translation(), a, 8.0), BruteForceCast(segments, poses[0].Translation(), a, 8.0));
}

}  // namespace
}  // namespace fleetmap::sim
