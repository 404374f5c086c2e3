#include "central_planner/core/segment_inside.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "shared/common/rng.hpp"
#include "tests/unit/planner/paths/test_shapes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::MultiPolygon;
using geometry::Segment;
using geometry::Vec2;

// An L-shaped room: the square [0,4]^2 without its top-right quarter; (2,2) is the reflex corner.
MultiPolygon LShape() {
  return {geometry::Polygon{{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {}}};
}

TEST(SegmentInsideTest, BasicCases) {
  const RegionIndex index(testing::SquareWithHole());
  EXPECT_TRUE(index.SegmentInside({{1, 1}, {9, 1}}));
  EXPECT_FALSE(index.SegmentInside({{1, 5}, {9, 5}}));    // through the hole
  EXPECT_FALSE(index.SegmentInside({{1, 1}, {11, 1}}));   // leaves the square
  EXPECT_FALSE(index.SegmentInside({{-1, 1}, {-2, 1}}));  // wholly outside
  EXPECT_TRUE(index.SegmentInside({{3, 3}, {3, 3}}));     // a point inside
  EXPECT_FALSE(index.SegmentInside({{5, 5}, {5, 5}}));    // a point in the hole
}

TEST(SegmentInsideTest, RunningAlongBoundaryEdgesIsInside) {
  const RegionIndex index(testing::SquareWithHole());
  EXPECT_TRUE(index.SegmentInside({{0, 0}, {10, 0}}));  // whole outer edge
  EXPECT_TRUE(index.SegmentInside({{2, 0}, {7, 0}}));   // part of it
  EXPECT_TRUE(index.SegmentInside({{4, 4}, {6, 4}}));   // a hole edge
  EXPECT_TRUE(index.SegmentInside({{3, 4}, {7, 4}}));   // along a hole edge and past both ends
  EXPECT_TRUE(index.SegmentInside({{0, 0}, {0, 10}}));
  EXPECT_FALSE(index.SegmentInside({{-2, 0}, {5, 0}}));  // collinear but starts outside
  // Along the boundary of the L through its reflex corner and on: leaves the region.
  const RegionIndex l_index(LShape());
  EXPECT_TRUE(l_index.SegmentInside({{4, 2}, {2, 2}}));
  EXPECT_TRUE(l_index.SegmentInside({{4, 2}, {0, 2}}));  // continues inside past the corner
  EXPECT_TRUE(l_index.SegmentInside({{2, 4}, {2, 1}}));   // along an edge, then into the room
  EXPECT_FALSE(l_index.SegmentInside({{4, 1}, {4, 3}}));  // along an edge, then out of its end
}

TEST(SegmentInsideTest, ReflexCornersAndNotches) {
  const RegionIndex index(LShape());
  EXPECT_TRUE(index.SegmentInside({{1, 3}, {3, 1}}));   // grazes the reflex corner (2,2)
  EXPECT_FALSE(index.SegmentInside({{1, 3.5}, {3.5, 1.5}}));  // cuts the notch's corner
  EXPECT_FALSE(index.SegmentInside({{1, 1}, {3, 3}}));  // through the corner into the notch
  EXPECT_FALSE(index.SegmentInside({{2, 3}, {4, 2}}));  // across the notch, both ends on the boundary
  EXPECT_TRUE(index.SegmentInside({{2, 2}, {0, 0}}));   // from the corner into the room
  EXPECT_FALSE(index.SegmentInside({{2, 2}, {3, 3}}));  // from the corner into the notch
}

// Distance from s to the nearest ring vertex of `region`.
double NearestVertex(const MultiPolygon& region, const Segment& s) {
  double best = std::numeric_limits<double>::infinity();
  for (const geometry::Polygon& poly : region) {
    for (const Vec2& v : poly.outer) best = std::min(best, geometry::DistanceToSegment(v, s));
    for (const geometry::Ring& h : poly.holes)
      for (const Vec2& v : h) best = std::min(best, geometry::DistanceToSegment(v, s));
  }
  return best;
}

TEST(SegmentInsideTest, AgreesWithDenseSampling) {
  geometry::Ring notch{{6.5, 6.5}, {8.5, 6.5}, {8.5, 7.5}, {7.5, 7.5}, {7.5, 8.5}, {6.5, 8.5}};
  const MultiPolygon region =
      geometry::Difference(testing::SquareWithHole(), {geometry::Polygon{notch, {}}});
  const RegionIndex index(region);
  Rng rng = MakeRng(11);
  std::uniform_real_distribution<double> u(-1.0, 11.0);
  int inside = 0;
  for (int k = 0; k < 1500; ++k) {
    const Segment s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    bool sampled = true;
    for (int i = 0; i <= 4000 && sampled; ++i)
      sampled = geometry::Contains(region, s.a + (i / 4000.0) * (s.b - s.a));
    const bool exact = index.SegmentInside(s);
    if (index.Contains(s.a) && index.Contains(s.b)) {
      EXPECT_EQ(index.SegmentInsideKnownEnds(s), exact) << s.a.transpose() << " -> " << s.b.transpose();
    }
    // Sampling can only miss a corner clipped by less than its step.
    if (exact != sampled) {
      EXPECT_FALSE(exact) << s.a.transpose() << " -> " << s.b.transpose();
      EXPECT_LT(NearestVertex(region, s), 0.005);
    }
    inside += exact;
  }
  EXPECT_GT(inside, 50);
  EXPECT_EQ(SegmentInside(region, {{1, 1}, {9, 1}}), index.SegmentInside({{1, 1}, {9, 1}}));
}

TEST(SegmentInsideTest, AdmissiblePolylines) {
  const MultiPolygon region = testing::SquareWithHole();
  EXPECT_TRUE(IsAdmissible(region, {{1, 1}, {9, 1}, {9, 9}}));
  EXPECT_FALSE(IsAdmissible(region, {{1, 1}, {9, 9}}));
  EXPECT_FALSE(IsAdmissible(region, {}));
  EXPECT_TRUE(IsAdmissible(region, {{1, 1}}));
}

TEST(SegmentInsideTest, BadRegionsThrowAndEmptyContainsNothing) {
  EXPECT_THROW(RegionIndex({geometry::Polygon{{{0, 0}, {1, 0}}, {}}}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RegionIndex({geometry::Polygon{{{0, 0}, {1, 0}, {nan, 1}}, {}}}), std::invalid_argument);
  const RegionIndex empty({});
  EXPECT_FALSE(empty.Contains({0, 0}));
  EXPECT_FALSE(empty.SegmentInside({{0, 0}, {1, 1}}));
  const RegionIndex index(LShape());
  EXPECT_FALSE(index.SegmentInside({{nan, 1}, {1, 1}}));
}

}  // namespace
}  // namespace fleetmap::planner
