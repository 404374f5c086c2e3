#pragma once
// Points and SE(2) poses in metres and radians. A Pose2 maps coordinates from its own
// (robot) frame to the parent (world) frame: p_world = R(theta) * p_robot + (x, y).
#include <Eigen/Core>

namespace fleetmap::geometry {

using Vec2 = Eigen::Vector2d;

// Wraps an angle to (-pi, pi].
double NormalizeAngle(double radians);

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 Translation() const { return {x, y}; }
  // This pose followed by `other` expressed in this pose's frame.
  Pose2 Compose(const Pose2& other) const;
  Pose2 Inverse() const;
  // Maps a point from this pose's frame to the parent frame.
  Vec2 Transform(const Vec2& p) const;
  // Maps a point from the parent frame into this pose's frame.
  Vec2 InverseTransform(const Vec2& p) const;
};

// The relative motion from `from` to `to`, expressed in `from`'s frame: from.Compose(d) == to.
Pose2 Between(const Pose2& from, const Pose2& to);

}  // namespace fleetmap::geometry
