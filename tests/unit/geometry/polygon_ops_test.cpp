#include "shared/geometry/polygon_ops.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fleetmap::geometry {
namespace {

Ring Rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Polygon RectPolygon(double x0, double y0, double x1, double y1) {
  return Polygon{Rect(x0, y0, x1, y1), {}};
}

// Every output ring is strictly simple with the documented orientation.
void ExpectValid(const MultiPolygon& polygons) {
  for (const Polygon& p : polygons) {
    EXPECT_TRUE(IsSimple(p.outer));
    EXPECT_TRUE(IsCounterClockwise(p.outer));
    for (const Ring& h : p.holes) {
      EXPECT_TRUE(IsSimple(h));
      EXPECT_FALSE(IsCounterClockwise(h));
    }
  }
}

TEST(PolygonOpsTest, UnionMergesOverlapsAndKeepsDisjointParts) {
  const MultiPolygon overlapping{RectPolygon(0, 0, 2, 2), RectPolygon(1, 1, 3, 3)};
  const MultiPolygon merged = Union(overlapping);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(Area(merged), 7.0, 1e-8);
  ExpectValid(merged);
  const MultiPolygon apart = Union({RectPolygon(0, 0, 1, 1)}, {RectPolygon(5, 5, 6, 7)});
  EXPECT_EQ(apart.size(), 2u);
  EXPECT_NEAR(Area(apart), 3.0, 1e-8);
}

TEST(PolygonOpsTest, ClockwiseInputIsNormalised) {
  Ring cw = Rect(0, 0, 2, 2);
  std::reverse(cw.begin(), cw.end());
  const MultiPolygon out = Union(MultiPolygon{Polygon{cw, {}}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(Area(out), 4.0, 1e-8);
  ExpectValid(out);
}

TEST(PolygonOpsTest, DifferenceMakesHolesAndIntersectionClips) {
  const MultiPolygon frame = Difference({RectPolygon(0, 0, 10, 10)}, {RectPolygon(2, 2, 8, 8)});
  ASSERT_EQ(frame.size(), 1u);
  ASSERT_EQ(frame[0].holes.size(), 1u);
  EXPECT_NEAR(Area(frame), 64.0, 1e-8);
  ExpectValid(frame);
  EXPECT_TRUE(Contains(frame, Vec2(1, 1)));
  EXPECT_FALSE(Contains(frame, Vec2(5, 5)));
  const MultiPolygon cut = Intersection(frame, {RectPolygon(-1, -1, 5, 5)});
  EXPECT_NEAR(Area(cut), 25.0 - 9.0, 1e-8);
  ExpectValid(cut);
  EXPECT_TRUE(Intersection({RectPolygon(0, 0, 1, 1)}, {RectPolygon(2, 2, 3, 3)}).empty());
}

TEST(PolygonOpsTest, IslandInsideHoleBecomesItsOwnPolygon) {
  const MultiPolygon frame = Difference({RectPolygon(0, 0, 10, 10)}, {RectPolygon(2, 2, 8, 8)});
  const MultiPolygon with_island = Union(frame, {RectPolygon(4, 4, 6, 6)});
  ASSERT_EQ(with_island.size(), 2u);
  EXPECT_NEAR(Area(with_island), 68.0, 1e-8);
  ExpectValid(with_island);
}

TEST(PolygonOpsTest, SquaresTouchingAtACornerGiveSimpleRings) {
  const MultiPolygon out = Union({RectPolygon(0, 0, 1, 1), RectPolygon(1, 1, 2, 2)});
  EXPECT_NEAR(Area(out), 2.0, 1e-8);
  ExpectValid(out);
}

TEST(PolygonOpsTest, ErodeAndDilateSquare) {
  const MultiPolygon square{RectPolygon(0, 0, 4, 4)};
  const MultiPolygon eroded = Offset(square, -1.0);
  ASSERT_EQ(eroded.size(), 1u);
  EXPECT_NEAR(Area(eroded), 4.0, 1e-6);
  // Dilation of a 2 x 2 square by 1: square + four 2 x 1 strips + a unit disc.
  const MultiPolygon dilated = Offset({RectPolygon(0, 0, 2, 2)}, 1.0);
  ASSERT_EQ(dilated.size(), 1u);
  // The arcs are inscribed polygons within 0.005 m of the circle: about 0.02 m^2 less.
  EXPECT_NEAR(Area(dilated), 12.0 + std::numbers::pi, 0.03);
  EXPECT_LT(Area(dilated), 12.0 + std::numbers::pi);
  ExpectValid(dilated);
  // Round joins: the corner of the dilation lies on the unit arc within the arc tolerance.
  const Box2 box = BoundingBox(dilated);
  EXPECT_NEAR(box.min.x(), -1.0, 1e-6);
  EXPECT_NEAR(box.max.y(), 3.0, 1e-6);
  EXPECT_FALSE(Contains(dilated, Vec2(-0.8, -0.8)));
}

TEST(PolygonOpsTest, ErodingAFrameGrowsTheHoleWithRoundCorners) {
  const MultiPolygon frame = Difference({RectPolygon(0, 0, 10, 10)}, {RectPolygon(2, 2, 8, 8)});
  const MultiPolygon eroded = Offset(frame, -0.5);
  ASSERT_EQ(eroded.size(), 1u);
  const double hole = 36.0 + 24.0 * 0.5 + std::numbers::pi * 0.25;
  EXPECT_NEAR(Area(eroded), 81.0 - hole, 0.01);
  ExpectValid(eroded);
}

TEST(PolygonOpsTest, ErosionSplitsANarrowNeckAndOpeningRestoresRooms) {
  // Two 4 x 4 rooms joined by a 0.4 m wide corridor.
  const MultiPolygon dumbbell =
      Union({RectPolygon(0, 0, 4, 4), RectPolygon(4, 1.8, 6, 2.2), RectPolygon(6, 0, 10, 4)});
  const MultiPolygon eroded = Offset(dumbbell, -0.3);
  EXPECT_EQ(eroded.size(), 2u);
  const MultiPolygon opened = Intersection(Offset(eroded, 0.3), dumbbell);
  // The rooms come back without the corridor and without the corners a disc cannot reach
  // (plus a little bulge at the corridor's mouth, where the corners of the mouth are far).
  const double corner_loss = 8 * 0.09 * (1.0 - std::numbers::pi / 4.0);
  EXPECT_GT(Area(opened), 32.0 - corner_loss - 0.03);
  EXPECT_LT(Area(opened), 32.0 + 0.1);
  EXPECT_FALSE(Contains(opened, Vec2(5.0, 2.0)));
  EXPECT_TRUE(Contains(opened, Vec2(3.9, 2.0)));
  EXPECT_FALSE(Contains(opened, Vec2(0.02, 0.02)));
}

TEST(PolygonOpsTest, OverlappingInputsAreMergedBeforeOffset) {
  // Eroding each half alone would lose the middle; the union is eroded instead.
  const MultiPolygon halves{RectPolygon(0, 0, 2, 2), RectPolygon(2, 0, 4, 2)};
  EXPECT_NEAR(Area(Offset(halves, -0.5)), 3.0, 1e-6);
}

TEST(PolygonOpsTest, EmptyAndDegenerateInputs) {
  EXPECT_TRUE(Union(MultiPolygon{}).empty());
  EXPECT_TRUE(Offset(MultiPolygon{}, 1.0).empty());
  const MultiPolygon flat{Polygon{{{0, 0}, {1, 0}, {2, 0}}, {}}};
  EXPECT_TRUE(Union(flat).empty());
  EXPECT_TRUE(Offset({RectPolygon(0, 0, 1, 1)}, -0.6).empty());
}

TEST(PolygonOpsTest, BadArgumentsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Union(MultiPolygon{Polygon{{{0, 0}, {nan, 0}, {1, 1}}, {}}}), std::invalid_argument);
  EXPECT_THROW(Offset({RectPolygon(0, 0, 1, 1)}, nan), std::invalid_argument);
  EXPECT_THROW(Offset({RectPolygon(0, 0, 1, 1)}, 1.0, OffsetOptions{0.0}), std::invalid_argument);
  EXPECT_THROW(Union({RectPolygon(0, 0, 1e300, 1)}), std::invalid_argument);
}

TEST(PolygonOpsTest, SimplifyStraightensStaircase) {
  // A 45-degree staircase of 0.05 m steps closed into a triangle.
  Ring stairs{{0, 0}};
  for (int i = 0; i < 20; ++i) {
    stairs.push_back({0.05 * (i + 1), 0.05 * i});
    stairs.push_back({0.05 * (i + 1), 0.05 * (i + 1)});
  }
  stairs.push_back({0, 1.0});
  const MultiPolygon raw = Union(MultiPolygon{Polygon{stairs, {}}});
  // Outer step corners lie 0.05 / sqrt(2) = 0.035 m off the diagonal.
  EXPECT_GT(SimplifyPolygons(raw, 0.03)[0].outer.size(), raw[0].outer.size() / 2);
  const MultiPolygon simple = SimplifyPolygons(raw, 0.04);
  ASSERT_EQ(simple.size(), 1u);
  EXPECT_LT(simple[0].outer.size(), raw[0].outer.size() / 4);
  EXPECT_NEAR(Area(simple), Area(raw), 0.05 * Area(raw));
  ExpectValid(simple);
}

}  // namespace
}  // namespace fleetmap::geometry
