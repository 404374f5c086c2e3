#include "shared/perception/line_fitter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tests/unit/perception/synthetic_scan.hpp"

namespace fleetmap::perception {
namespace {

using testing::BoxWalls;
using testing::CastScan;
using testing::Deg;
using testing::ScanSpec;

// A 6 m x 6 m room seen from its centre; beams offset by half a degree so that no beam hits a
// corner exactly.
ScanSpec RoomSpec() {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi + Deg(0.5);
  return spec;
}

TEST(LineFitterTest, SquareRoomGivesFourLinesOfTheRightLength) {
  const auto walls = BoxWalls(-3, -3, 3, 3);
  const LaserScan scan = CastScan(walls, RoomSpec());
  const LineFitResult fit = LineFitter().Fit(scan);
  ASSERT_EQ(fit.status, FitStatus::kOk);
  ASSERT_EQ(fit.NumLines(), 4u);
  EXPECT_EQ(fit.clusters.size(), 1u);  // one closed cluster around the room
  std::size_t points = 0;
  for (const auto& line : fit.clusters[0].lines) {
    // The end points lie on the first and last supporting beams: compare with the true hits.
    const geometry::Vec2 a = scan.Point(line.first_index), b = scan.Point(line.last_index);
    EXPECT_NEAR(line.segment.Length(), (b - a).norm(), 0.02);
    EXPECT_NEAR((line.segment.a - a).norm(), 0.0, 1e-9);
    EXPECT_GT(line.segment.Length(), 5.8);
    EXPECT_LT(line.rms_residual_m, 1e-9);
    points += line.num_points;
  }
  EXPECT_EQ(points, 360u);
}

TEST(LineFitterTest, NoiseKeepsLineCountAndResidualNearSigma) {
  const auto walls = BoxWalls(-3, -3, 3, 3);
  std::size_t four_lines = 0;
  double residual = 0.0;
  const int kRuns = 20;
  for (int seed = 1; seed <= kRuns; ++seed) {
    ScanSpec spec = RoomSpec();
    spec.noise_sigma_m = 0.01;
    spec.seed = std::uint32_t(seed);
    const LineFitResult fit = LineFitter().Fit(CastScan(walls, spec));
    if (fit.NumLines() == 4) ++four_lines;
    residual += fit.MeanRmsResidual() / kRuns;
  }
  EXPECT_GE(four_lines, std::size_t(kRuns - 1));
  // Range noise of 1 cm is about 0.9 cm perpendicular to walls seen within +-45 degrees.
  EXPECT_NEAR(residual, 0.01, 0.002);
}

TEST(LineFitterTest, CollinearPointsGiveOneLine) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(1);
  spec.beams = 181;
  spec.range_max = 4.0;  // the wall x = 2 returns within +-60 degrees: 120 degrees of bearing
  const LaserScan scan = CastScan({{{2, -10}, {2, 10}}}, spec);
  const LineFitResult fit = LineFitter().Fit(scan);
  ASSERT_EQ(fit.NumLines(), 1u);
  const auto& line = fit.clusters[0].lines[0];
  EXPECT_NEAR(line.segment.a.x(), 2.0, 1e-9);
  EXPECT_NEAR(line.segment.b.x(), 2.0, 1e-9);
  EXPECT_NEAR(line.segment.Length(), 2.0 * 2.0 * std::tan(Deg(59)), 1e-6);
}

TEST(LineFitterTest, BeamsExactlyAtZeroAndPiAreHandled) {
  ScanSpec spec;
  spec.angle_min = 0.0;  // beams at exactly 0, pi/2, pi, 3 pi/2
  const LaserScan scan = CastScan(BoxWalls(-2, -1, 4, 3), spec);
  const LineFitResult fit = LineFitter().Fit(scan);
  ASSERT_EQ(fit.NumLines(), 4u);
  double total = 0.0;
  for (const auto& line : fit.clusters[0].lines) {
    EXPECT_TRUE(line.segment.a.allFinite() && line.segment.b.allFinite());
    total += line.segment.Length();
  }
  EXPECT_GT(total, 19.0);  // perimeter 20 minus the corner gaps
  EXPECT_LT(total, 20.0);
}

TEST(LineFitterTest, CornerSplitsALine) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(0.5);
  spec.beams = 361;
  const LaserScan scan = CastScan({{{2, -3}, {2, 2}}, {{2, 2}, {-3, 2}}}, spec);
  const LineFitResult fit = LineFitter().Fit(scan);
  ASSERT_EQ(fit.NumLines(), 2u);
  const auto& lines = fit.clusters[0].lines;
  EXPECT_NEAR(lines[0].segment.b.x(), 2.0, 1e-9);
  EXPECT_NEAR(lines[1].segment.a.y(), 2.0, 1e-9);
  EXPECT_LT(lines[0].last_index, lines[1].first_index);
}

TEST(LineFitterTest, DegenerateScans) {
  LaserScan scan;
  scan.ranges.assign(181, scan.range_max);
  EXPECT_EQ(LineFitter().Fit(scan).status, FitStatus::kNoReturns);
  scan.ranges.assign(181, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(LineFitter().Fit(scan).status, FitStatus::kNoReturns);
  scan.ranges[90] = 2.0;
  const LineFitResult one = LineFitter().Fit(scan);
  EXPECT_EQ(one.status, FitStatus::kNoClusters);
  EXPECT_EQ(one.dropped_clusters, 1u);
  EXPECT_EQ(LineFitter().Fit(LaserScan{}).status, FitStatus::kNoReturns);
}

TEST(LineFitterTest, RobotAgainstAWall) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(1);
  spec.beams = 181;
  const LaserScan scan = CastScan({{{0.03, -20}, {0.03, 20}}}, spec);
  const LineFitResult fit = LineFitter().Fit(scan);
  ASSERT_EQ(fit.status, FitStatus::kOk);
  for (const auto& c : fit.clusters)
    for (const auto& l : c.lines) {
      EXPECT_NEAR(l.segment.a.x(), 0.03, 1e-6);
      EXPECT_NEAR(l.segment.b.x(), 0.03, 1e-6);
    }
}

TEST(LineFitterTest, ConcurrentFitsMatchSequentialOnes) {
  // Two scan geometries alternate, so each thread's cached beam table is rebuilt often.
  std::vector<LaserScan> scans;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    ScanSpec spec = seed % 2 ? RoomSpec() : ScanSpec{};
    if (seed % 2 == 0) spec.angle_min = -std::numbers::pi / 2, spec.angle_increment = Deg(0.5);
    spec.beams = seed % 2 ? 360 : 361;
    spec.noise_sigma_m = 0.01;
    spec.seed = seed;
    scans.push_back(CastScan(BoxWalls(-2, -3, 4, 3), spec));
  }
  const LineFitter fitter;
  std::vector<std::size_t> expected;
  for (const auto& scan : scans) expected.push_back(fitter.Fit(scan).NumLines());
  std::vector<std::size_t> mismatches(2, 0);
  auto work = [&](std::size_t t) {
    for (int rep = 0; rep < 200; ++rep)
      for (std::size_t i = t; i < scans.size(); i += 1 + t)
        if (fitter.Fit(scans[i]).NumLines() != expected[i]) ++mismatches[t];
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(mismatches[0] + mismatches[1], 0u);
}

TEST(LineFitterTest, BadInputThrows) {
  LaserScan scan;
  scan.ranges.assign(10, 1.0);
  scan.angle_increment = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LineFitter().Fit(scan), std::invalid_argument);
  scan.angle_increment = -0.1;
  EXPECT_THROW(LineFitter().Fit(scan), std::invalid_argument);
  scan.angle_increment = 1.0;  // 10 beams of 1 rad overlap
  EXPECT_THROW(LineFitter().Fit(scan), std::invalid_argument);
  LineFitterOptions bad;
  bad.min_line_points = 1;
  EXPECT_THROW(LineFitter{bad}, std::invalid_argument);
  bad = {};
  bad.split_distance_m = 0.0;
  EXPECT_THROW(LineFitter{bad}, std::invalid_argument);
  bad = {};
  bad.max_piece_span_rad = Deg(179);
  EXPECT_THROW(LineFitter{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::perception
