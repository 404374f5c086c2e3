#include "shared/perception/local_region.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "tests/unit/perception/synthetic_scan.hpp"

namespace fleetmap::perception {
namespace {

using geometry::EdgeKind;
using geometry::PolygonCheck;
using testing::BoxWalls;
using testing::CastScan;
using testing::Deg;
using testing::ScanSpec;

LocalRegion BuildFor(const LaserScan& scan, LocalRegionOptions options = {}) {
  return LocalRegionBuilder(options).Build(scan, LineFitter().Fit(scan));
}

TEST(LocalRegionTest, SquareRoomFromTheCentre) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi + Deg(0.5);
  const LaserScan scan = CastScan(BoxWalls(-3, -3, 3, 3), spec);
  const LocalRegion region = BuildFor(scan);
  ASSERT_EQ(region.status, RegionStatus::kOk);
  ASSERT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk);
  const auto& ring = region.polygon.outer;
  EXPECT_NEAR(geometry::SignedArea(ring.vertices), 36.0, 0.05);
  // Full 360: no origin vertex; the four walls meet at their corners, all FULL.
  ASSERT_EQ(ring.vertices.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(ring.kinds[i], EdgeKind::kFull);
    EXPECT_NEAR(geometry::Edge(ring.vertices, i).Length(), 6.0, 0.02);
  }
  EXPECT_EQ(region.corners, 4u);
  EXPECT_EQ(region.end_points, 0u);
}

TEST(LocalRegionTest, NoisyRoomStaysSimpleWithAreaNearTheRoom) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    ScanSpec spec;
    spec.noise_sigma_m = 0.01;
    spec.seed = seed;
    const LocalRegion region = BuildFor(CastScan(BoxWalls(-2, -3, 4, 3), spec));
    ASSERT_EQ(region.status, RegionStatus::kOk);
    EXPECT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk);
    EXPECT_NEAR(geometry::SignedArea(region.polygon.outer.vertices), 36.0, 0.5) << seed;
    EXPECT_NEAR(geometry::LengthOfKind(region.polygon, EdgeKind::kFull), 24.0, 0.3) << seed;
  }
}

TEST(LocalRegionTest, CorridorDoorGapIsAFreeEdge) {
  // Corridor 2 m wide along x; the left wall (y = 1) has a door from x = 1 to x = 2.
  const std::vector<geometry::Segment> walls = {
      {{-10, -1}, {10, -1}}, {{10, 1}, {2, 1}}, {{1, 1}, {-10, 1}}};
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(0.5);
  spec.beams = 361;
  const LaserScan scan = CastScan(walls, spec);
  const LocalRegion region = BuildFor(scan);
  ASSERT_EQ(region.status, RegionStatus::kOk);
  ASSERT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk);
  const auto& ring = region.polygon.outer;
  // Limited FOV: the robot is on the boundary (FOV sides); the region reaches through the door.
  EXPECT_TRUE(geometry::Contains(ring.vertices, {0.0, 0.0}));
  EXPECT_FALSE(geometry::Contains(ring.vertices, {-0.01, 0.0}));
  EXPECT_TRUE(geometry::Contains(ring.vertices, {3.0, 2.5}));
  EXPECT_FALSE(geometry::Contains(ring.vertices, {0.5, 1.5}));
  bool free_from_door_near = false, free_into_door_far = false;
  for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
    const auto prev = ring.kinds[(i + ring.vertices.size() - 1) % ring.vertices.size()];
    const geometry::Vec2& v = ring.vertices[i];
    // CCW from -90 deg: the far door post (2, 1) comes first, then the near one (1, 1).
    if ((v - geometry::Vec2(2, 1)).norm() < 0.05 && prev == EdgeKind::kFull &&
        ring.kinds[i] == EdgeKind::kFree)
      free_into_door_far = true;
    if ((v - geometry::Vec2(1, 1)).norm() < 0.05 && prev == EdgeKind::kFree &&
        ring.kinds[i] == EdgeKind::kFull)
      free_from_door_near = true;
  }
  EXPECT_TRUE(free_into_door_far);
  EXPECT_TRUE(free_from_door_near);
  EXPECT_GE(region.end_points, 4u);
}

// A wall seen end-on (a box from x = 2 to 5 beside the 0-degree beam, a far wall at x = 6):
// the beams beside its end face pass it and return from 6 m. Neither saw the wedge beyond the
// end face between their rays, and the wall lies in it (docs/benchmark.md, problem 2). The
// straight FREE chord from the far return to the end face claimed part of the wall as seen
// free space; the boundary now turns at the nearer range.
TEST(LocalRegionTest, DepthStepsKeepTheUnseenWedgeBehindAWallEndOut) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(1);
  spec.beams = 181;
  for (const double width : {0.1, 0.3}) {  // 3 returns (a dropped cluster) or a fitted line
    const auto walls = [&] {
      auto w = BoxWalls(2.0, 0.01, 5.0, 0.01 + width);
      w.push_back({{6, -20}, {6, 20}});
      return w;
    }();
    const LaserScan scan = CastScan(walls, spec);
    const geometry::Vec2 inside_wall(3.0, 0.02), seen(1.5, 0.0), beside(5.0, -0.3);
    const LocalRegion turned = BuildFor(scan);
    ASSERT_EQ(turned.status, RegionStatus::kOk) << width;
    ASSERT_EQ(geometry::Validate(turned.polygon), PolygonCheck::kOk) << width;
    EXPECT_FALSE(geometry::Contains(turned.polygon.outer.vertices, inside_wall)) << width;
    EXPECT_TRUE(geometry::Contains(turned.polygon.outer.vertices, seen)) << width;
    EXPECT_TRUE(geometry::Contains(turned.polygon.outer.vertices, beside)) << width;
    LocalRegionOptions chords;
    chords.depth_step_m = 0.0;
    const LocalRegion straight = BuildFor(scan, chords);
    ASSERT_EQ(straight.status, RegionStatus::kOk) << width;
    EXPECT_TRUE(geometry::Contains(straight.polygon.outer.vertices, inside_wall)) << width;
    // The turn removes only the wedge: a sliver of less than a square metre.
    const double lost = geometry::SignedArea(straight.polygon.outer.vertices) -
                        geometry::SignedArea(turned.polygon.outer.vertices);
    EXPECT_GT(lost, 0.0) << width;
    EXPECT_LT(lost, 1.0) << width;
  }
}

TEST(LocalRegionTest, RangeLimitCutsLinesIntoFreeArcs) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(0.5);
  spec.beams = 361;
  spec.range_max = 30.0;
  const LaserScan scan = CastScan({{{3, -20}, {3, 20}}}, spec);  // a long wall ahead
  LocalRegionOptions options;
  options.range_limit_m = 5.0;
  const LocalRegion region = BuildFor(scan, options);
  ASSERT_EQ(region.status, RegionStatus::kOk);
  ASSERT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk);
  for (const auto& v : region.polygon.outer.vertices) EXPECT_LE(v.norm(), 5.0 + 1e-9);
  // The part of the wall inside 5 m is FULL: 2 * 4 m.
  EXPECT_NEAR(geometry::LengthOfKind(region.polygon, EdgeKind::kFull), 8.0, 0.02);
  EXPECT_EQ(region.end_points, 2u);
}

TEST(LocalRegionTest, NoReturnsGivesTheFreeSectorOrDisc) {
  LaserScan scan;  // 180 degrees
  scan.angle_increment = Deg(1);
  scan.ranges.assign(181, scan.range_max);
  LocalRegionOptions full_range;  // free space trusted to the 8 m range
  full_range.min_obstacle_width_m = 0.0;
  const LocalRegion sector = BuildFor(scan, full_range);
  ASSERT_EQ(sector.status, RegionStatus::kNoReturns);
  ASSERT_EQ(geometry::Validate(sector.polygon), PolygonCheck::kOk);
  EXPECT_EQ(geometry::LengthOfKind(sector.polygon, EdgeKind::kFull), 0.0);
  const double half_disc = 0.5 * std::numbers::pi * 64.0;
  EXPECT_NEAR(geometry::SignedArea(sector.polygon.outer.vertices), half_disc, 0.01 * half_disc);
  scan.angle_min = -std::numbers::pi;
  scan.ranges.assign(360, std::numeric_limits<double>::infinity());
  const LocalRegion disc = BuildFor(scan, full_range);
  ASSERT_EQ(disc.status, RegionStatus::kNoReturns);
  ASSERT_EQ(geometry::Validate(disc.polygon), PolygonCheck::kOk);
  for (const auto& v : disc.polygon.outer.vertices) EXPECT_NEAR(v.norm(), 8.0, 1e-9);
  EXPECT_NEAR(geometry::SignedArea(disc.polygon.outer.vertices), 2 * half_disc, 0.02 * half_disc);
  // By default free space is trusted only to 0.1 m / 1 degree = 5.73 m.
  const double trusted = 0.1 / Deg(1);
  EXPECT_NEAR(TrustedRange(scan, {}), trusted, 1e-12);
  for (const auto& v : BuildFor(scan).polygon.outer.vertices) EXPECT_NEAR(v.norm(), trusted, 1e-9);
}

// A 0.1 m wall seen end-on at 7.6 m lies between two beams 1 degree apart (13 cm there): no beam
// returns from it. With free space trusted to the 8 m range the region claims the wall free
// (the union map would keep it free for good: docs/benchmark.md, problem 9); with the default
// min_obstacle_width_m it stops at 5.73 m, where a 0.1 m obstacle cannot fit between beams.
TEST(LocalRegionTest, AThinWallBetweenTwoBeamsIsNotClaimedFree) {
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(1);
  spec.beams = 181;  // beam 90 along +x, beam 91 at 1 degree (y = 0.1327 at x = 7.6)
  const LaserScan scan = CastScan(BoxWalls(7.6, 0.02, 9.0, 0.12), spec);
  for (std::size_t i = 0; i < scan.size(); ++i) ASSERT_FALSE(scan.IsReturn(i)) << "beam " << i;
  const geometry::Vec2 in_wall(7.7, 0.07);
  LocalRegionOptions full_range;
  full_range.min_obstacle_width_m = 0.0;
  EXPECT_TRUE(geometry::Contains(BuildFor(scan, full_range).polygon.outer.vertices, in_wall));
  const LocalRegion region = BuildFor(scan);
  ASSERT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk);
  EXPECT_FALSE(geometry::Contains(region.polygon.outer.vertices, in_wall));
  EXPECT_TRUE(geometry::Contains(region.polygon.outer.vertices, geometry::Vec2(5.6, 0.07)));
}

TEST(LocalRegionTest, DegenerateAndShortRangeScans) {
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = Deg(1);
  scan.ranges.assign(360, 0.03);  // every return within 3 cm
  const LocalRegion tiny = BuildFor(scan);
  EXPECT_EQ(tiny.status, RegionStatus::kDegenerate);
  EXPECT_TRUE(tiny.polygon.outer.vertices.empty());
  EXPECT_EQ(BuildFor(LaserScan{}).status, RegionStatus::kDegenerate);
  // Against a wall 5 cm ahead: a valid region, mostly behind... the wall is FULL.
  ScanSpec spec;
  spec.angle_min = -std::numbers::pi / 2;
  spec.angle_increment = Deg(1);
  spec.beams = 181;
  const LocalRegion wall = BuildFor(CastScan({{{0.05, -20}, {0.05, 20}}}, spec));
  ASSERT_EQ(wall.status, RegionStatus::kOk);
  EXPECT_EQ(geometry::Validate(wall.polygon), PolygonCheck::kOk);
  for (const auto& v : wall.polygon.outer.vertices) EXPECT_LE(v.x(), 0.05 + 1e-9);
}

TEST(LocalRegionTest, BadInputThrows) {
  LaserScan scan;
  scan.ranges.assign(181, 2.0);
  const LineFitResult fit = LineFitter().Fit(scan);
  LaserScan other = scan;
  other.ranges.resize(50);
  EXPECT_THROW(LocalRegionBuilder().Build(other, fit), std::invalid_argument);
  scan.range_max = std::numeric_limits<double>::infinity();
  EXPECT_THROW(LocalRegionBuilder().Build(scan, fit), std::invalid_argument);
  LocalRegionOptions bad;
  bad.arc_step_rad = 0.0;
  EXPECT_THROW(LocalRegionBuilder{bad}, std::invalid_argument);
  bad = {};
  bad.range_limit_m = -1.0;
  EXPECT_THROW(LocalRegionBuilder{bad}, std::invalid_argument);
  bad = {};
  bad.depth_step_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LocalRegionBuilder{bad}, std::invalid_argument);
  bad = {};
  bad.min_obstacle_width_m = -0.1;
  EXPECT_THROW(LocalRegionBuilder{bad}, std::invalid_argument);
}

// Random scans, including NaN, infinities, negative and tiny ranges, odd geometries.
LaserScan RandomScan(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LaserScan scan;
  const std::size_t n = 1 + std::size_t(unit(rng) * 400);
  const bool full = unit(rng) < 0.3;
  scan.angle_min = (unit(rng) - 0.5) * 8.0;
  scan.angle_increment = full ? 2 * std::numbers::pi / double(n)
                              : unit(rng) * 2 * std::numbers::pi / double(n);
  scan.range_max = 0.5 + unit(rng) * 30.0;
  double r = unit(rng) * scan.range_max;
  for (std::size_t i = 0; i < n; ++i) {
    const double pick = unit(rng);
    if (pick < 0.03) scan.ranges.push_back(std::numeric_limits<double>::quiet_NaN());
    else if (pick < 0.05) scan.ranges.push_back(std::numeric_limits<double>::infinity());
    else if (pick < 0.06) scan.ranges.push_back(-std::numeric_limits<double>::infinity());
    else if (pick < 0.08) scan.ranges.push_back(-unit(rng));
    else if (pick < 0.10) scan.ranges.push_back(unit(rng) * 1e-3);
    else if (pick < 0.20) scan.ranges.push_back(r = unit(rng) * scan.range_max * 1.2);
    else scan.ranges.push_back(r = std::abs(r + (unit(rng) - 0.5) * 0.1));  // smooth walls
  }
  return scan;
}

TEST(LocalRegionTest, FuzzNeverCrashesNorEmitsInvalidOutput) {
  std::mt19937 rng(20240611);
  std::size_t ok = 0;
  for (int iteration = 0; iteration < 1000; ++iteration) {
    const LaserScan scan = RandomScan(rng);
    const LineFitResult fit = LineFitter().Fit(scan);
    for (const auto& c : fit.clusters)
      for (const auto& l : c.lines) {
        ASSERT_TRUE(l.segment.a.allFinite() && l.segment.b.allFinite()) << iteration;
        ASSERT_TRUE(std::isfinite(l.rms_residual_m)) << iteration;
      }
    const LocalRegion region = LocalRegionBuilder().Build(scan, fit);
    if (region.status != RegionStatus::kDegenerate) {
      ASSERT_EQ(geometry::Validate(region.polygon), PolygonCheck::kOk) << iteration;
      ++ok;
    }
  }
  EXPECT_GT(ok, 900u);  // the generator rarely makes scans with nothing usable
}

}  // namespace
}  // namespace fleetmap::perception
