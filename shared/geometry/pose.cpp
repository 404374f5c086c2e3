#include "shared/geometry/pose.hpp"

#include <cmath>
#include <numbers>

namespace fleetmap::geometry {

double NormalizeAngle(double radians) {
  double a = std::remainder(radians, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

Pose2 Pose2::Compose(const Pose2& other) const {
  const Vec2 t = Transform(other.Translation());
  return {t.x(), t.y(), NormalizeAngle(theta + other.theta)};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-(c * x + s * y), -(-s * x + c * y), NormalizeAngle(-theta)};
}

Vec2 Pose2::Transform(const Vec2& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y};
}

Vec2 Pose2::InverseTransform(const Vec2& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double dx = p.x() - x, dy = p.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Pose2 Between(const Pose2& from, const Pose2& to) { return from.Inverse().Compose(to); }

}  // namespace fleetmap::geometry
