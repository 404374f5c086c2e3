#include "shared/geometry/labelled_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include <limits>

namespace fleetmap::geometry {
namespace {

LabelledPolygon Triangle() {
  return {{{{0, 0}, {2, 0}, {0, 2}}, {EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFull}}, {}};
}

TEST(LabelledPolygonTest, ValidatesGoodPolygon) { EXPECT_EQ(Validate(Triangle()), PolygonCheck::kOk); }

TEST(LabelledPolygonTest, RejectsEachKindOfBadInput) {
  auto p = Triangle();
  p.outer.kinds.pop_back();
  EXPECT_EQ(Validate(p), PolygonCheck::kLabelCountMismatch);
  p = Triangle();
  p.outer.vertices[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Validate(p), PolygonCheck::kNonFinite);
  p = Triangle();
  std::swap(p.outer.vertices[1], p.outer.vertices[2]);
  EXPECT_EQ(Validate(p), PolygonCheck::kWrongOrientation);
  p = {{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, std::vector<EdgeKind>(4, EdgeKind::kFull)}, {}};
  EXPECT_EQ(Validate(p), PolygonCheck::kNotSimple);
  p = {{{{0, 0}, {1, 1}}, std::vector<EdgeKind>(2, EdgeKind::kFull)}, {}};
  EXPECT_EQ(Validate(p), PolygonCheck::kTooFewVertices);
}

TEST(LabelledPolygonTest, EdgesOfKindAndTransform) {
  const auto p = Triangle();
  EXPECT_EQ(EdgesOfKind(p, EdgeKind::kFull).size(), 2u);
  EXPECT_NEAR(LengthOfKind(p, EdgeKind::kFree), std::sqrt(8.0), 1e-12);
  const auto moved = Transform(p, Pose2{10, 0, 0});
  EXPECT_NEAR(moved.outer.vertices[0].x(), 10.0, 1e-12);
  EXPECT_EQ(moved.outer.kinds, p.outer.kinds);
}

}  // namespace
}  // namespace fleetmap::geometry
