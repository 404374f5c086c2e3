#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "shared/common/rng.hpp"
#include "tests/unit/planner/paths/test_shapes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::MultiPolygon;
using geometry::Vec2;

double DistanceToBoundary(const MultiPolygon& region, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const auto scan = [&](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      best = std::min(best, geometry::DistanceToSegment(p, geometry::Edge(ring, i)));
  };
  for (const geometry::Polygon& poly : region) {
    scan(poly.outer);
    for (const geometry::Ring& h : poly.holes) scan(h);
  }
  return best;
}

TEST(SafeRegionTest, SquareShrinksByRadiusAndMargin) {
  const MultiPolygon square = testing::RectRegion(0, 0, 10, 10);
  SafeRegionOptions options;
  options.robot_radius_m = 0.25;
  options.margin_m = 0.0;
  EXPECT_NEAR(geometry::Area(ComputeSafeRegion(square, options)), 9.5 * 9.5, 1e-6);
  options.margin_m = 0.05;
  EXPECT_NEAR(geometry::Area(ComputeSafeRegion(square, options)), 9.4 * 9.4, 1e-6);
}

TEST(SafeRegionTest, NarrowPassageCloses) {
  // Two rooms joined by a 0.4 m door: a robot of radius 0.25 cannot pass.
  const MultiPolygon rooms = geometry::Union(
      {geometry::Polygon{testing::Rect(0, 0, 4, 4), {}}, geometry::Polygon{testing::Rect(4, 1.8, 5, 2.2), {}},
       geometry::Polygon{testing::Rect(5, 0, 9, 4), {}}});
  EXPECT_EQ(ComputeSafeRegion(rooms, {}).size(), 2u);
}

TEST(SafeRegionTest, EveryPointKeepsTheClearance) {
  const MultiPolygon explored = geometry::Union(testing::UCorridor(), testing::SquareWithHole());
  SafeRegionOptions options;
  const MultiPolygon safe = ComputeSafeRegion(explored, options);
  ASSERT_FALSE(safe.empty());
  const geometry::Box2 box = geometry::BoundingBox(safe);
  Rng rng = MakeRng(7);
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    if (!geometry::Contains(safe, p)) continue;
    ++checked;
    ASSERT_TRUE(geometry::Contains(explored, p));
    ASSERT_GE(DistanceToBoundary(explored, p), options.robot_radius_m) << p.transpose();
  }
  EXPECT_GT(checked, 5000);
  // The boundary vertices themselves keep radius + margin up to Clipper's arc tolerance.
  for (const geometry::Polygon& poly : safe)
    for (const Vec2& v : poly.outer)
      EXPECT_GE(DistanceToBoundary(explored, v), options.robot_radius_m + options.margin_m - 0.006);
}

TEST(SafeRegionTest, BadOptionsThrow) {
  SafeRegionOptions options;
  options.robot_radius_m = -1.0;
  EXPECT_THROW(ComputeSafeRegion(testing::RectRegion(0, 0, 1, 1), options), std::invalid_argument);
  options.robot_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ComputeSafeRegion(testing::RectRegion(0, 0, 1, 1), options), std::invalid_argument);
  options = {};
  options.margin_m = -0.1;
  EXPECT_THROW(ComputeSafeRegion(testing::RectRegion(0, 0, 1, 1), options), std::invalid_argument);
  EXPECT_TRUE(ComputeSafeRegion({}, {}).empty());
}

}  // namespace
}  // namespace fleetmap::planner
