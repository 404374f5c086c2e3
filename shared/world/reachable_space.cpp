#include "shared/world/reachable_space.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "shared/common/rng.hpp"
#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::world {

namespace {

void CheckRadius(double radius) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw std::invalid_argument("robot_radius must be finite and non-negative");
}

geometry::Polygon BoxPolygon(const geometry::Box2& box) {
  return {{box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}}, {}};
}

// Uniform double in [0, 1) from the top 53 bits, identical on every standard library.
double Uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

bool ReachesBorder(const geometry::Polygon& p, const geometry::Box2& bounds, double gap) {
  const geometry::Box2 b = geometry::BoundingBox(p.outer);
  const double slack = gap + 1e-3;
  return b.min.x() <= bounds.min.x() + slack || b.min.y() <= bounds.min.y() + slack ||
         b.max.x() >= bounds.max.x() - slack || b.max.y() >= bounds.max.y() - slack;
}

}  // namespace

geometry::MultiPolygon FreeSpace(const World& world) {
  if (world.bounds.IsEmpty()) throw std::invalid_argument("FreeSpace: world has empty bounds");
  return geometry::Difference({BoxPolygon(world.bounds)}, world.obstacles);
}

geometry::MultiPolygon ReachableFreeSpace(const World& world,
                                          const std::vector<geometry::Pose2>& starts,
                                          double robot_radius) {
  CheckRadius(robot_radius);
  const geometry::MultiPolygon free = FreeSpace(world);
  geometry::MultiPolygon kept;
  for (geometry::Polygon& component : geometry::Offset(free, -robot_radius)) {
    for (const geometry::Pose2& s : starts) {
      if (geometry::Contains(component, s.Translation())) {
        kept.push_back(std::move(component));
        break;
      }
    }
  }
  if (kept.empty()) return {};
  return geometry::Intersection(geometry::Offset(kept, robot_radius), free);
}

geometry::Polygon StartRegion(const World& world, double robot_radius) {
  CheckRadius(robot_radius);
  const double clearance = robot_radius + kStartClearanceMarginM;
  const geometry::MultiPolygon eroded = geometry::Offset(FreeSpace(world), -clearance);
  const geometry::Polygon* best_inside = nullptr;
  const geometry::Polygon* best_any = nullptr;
  for (const geometry::Polygon& p : eroded) {
    const double area = geometry::Area(p);
    if (best_any == nullptr || area > geometry::Area(*best_any)) best_any = &p;
    if (!ReachesBorder(p, world.bounds, clearance) &&
        (best_inside == nullptr || area > geometry::Area(*best_inside)))
      best_inside = &p;
  }
  if (best_inside != nullptr) return *best_inside;
  return best_any != nullptr ? *best_any : geometry::Polygon{};
}

std::vector<geometry::Pose2> PickStartPoses(const World& world, std::size_t count,
                                            double robot_radius, std::uint64_t seed,
                                            double min_separation_m) {
  if (!std::isfinite(min_separation_m) || min_separation_m < 0.0)
    throw std::invalid_argument("min_separation_m must be finite and non-negative");
  const geometry::Polygon region = StartRegion(world, robot_radius);
  std::vector<geometry::Pose2> poses;
  if (count == 0 || region.outer.size() < 3) return poses;
  const geometry::Box2 box = geometry::BoundingBox(region.outer);
  Rng rng = MakeRng(seed, /*stream=*/0x5741525453ULL);  // "STARTS"
  const std::size_t max_draws = 200 * count + 2000;
  for (std::size_t draw = 0; draw < max_draws && poses.size() < count; ++draw) {
    const geometry::Vec2 p(box.min.x() + Uniform01(rng) * box.Width(),
                           box.min.y() + Uniform01(rng) * box.Height());
    const double theta = (2.0 * Uniform01(rng) - 1.0) * std::numbers::pi;
    if (!geometry::Contains(region, p)) continue;
    bool apart = true;
    for (const geometry::Pose2& q : poses)
      apart = apart && (q.Translation() - p).norm() >= min_separation_m;
    if (apart) poses.push_back({p.x(), p.y(), theta});
  }
  return poses;
}

}  // namespace fleetmap::world
