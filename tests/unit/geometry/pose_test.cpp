#include "shared/geometry/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fleetmap::geometry {
namespace {

TEST(PoseTest, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(0.25 - 4 * std::numbers::pi), 0.25, 1e-12);
}

TEST(PoseTest, ComposeWithInverseIsIdentity) {
  const Pose2 p{1.5, -2.0, 0.7};
  const Pose2 id = p.Compose(p.Inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(PoseTest, TransformAndInverseTransformRoundTrip) {
  const Pose2 p{1.0, 2.0, std::numbers::pi / 2};
  const Vec2 w = p.Transform({1.0, 0.0});
  EXPECT_NEAR(w.x(), 1.0, 1e-12);
  EXPECT_NEAR(w.y(), 3.0, 1e-12);
  const Vec2 r = p.InverseTransform(w);
  EXPECT_NEAR(r.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.y(), 0.0, 1e-12);
}

TEST(PoseTest, BetweenRecoversRelativeMotion) {
  const Pose2 a{1.0, 1.0, 0.3}, b{2.0, -1.0, -1.2};
  const Pose2 back = a.Compose(Between(a, b));
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
}

}  // namespace
}  // namespace fleetmap::geometry
