#include "tests/unit/map/route_regions.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "shared/common/rng.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "shared/sim/laser_simulator.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace fleetmap::map::testing {

namespace {

// True when the straight move from a to b stays inside the region (checked every 5 cm).
bool MoveInside(const geometry::Polygon& region, const geometry::Vec2& a, const geometry::Vec2& b) {
  const int steps = int(std::ceil((b - a).norm() / 0.05)) + 1;
  for (int i = 0; i <= steps; ++i)
    if (!geometry::Contains(region, a + (b - a) * (double(i) / steps))) return false;
  return true;
}

}  // namespace

RouteRegions MakeRouteRegions(const char* path, std::size_t count, std::uint64_t seed) {
  RouteRegions out;
  out.world = world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) + "/" + path);
  const geometry::Polygon safe = world::StartRegion(out.world, 0.25);
  const auto starts = world::PickStartPoses(out.world, 1, 0.25, seed);
  if (starts.empty()) return out;
  const sim::LaserSimulator laser(out.world, sim::LaserSimOptions{});
  const perception::LineFitter fitter;
  const perception::LocalRegionBuilder builder;
  Rng rng = MakeRng(seed, 1);
  std::normal_distribution<double> turn(0.0, 0.5);
  std::uniform_real_distribution<double> any(-std::numbers::pi, std::numbers::pi);
  geometry::Pose2 pose = starts.front();
  while (out.regions.size() < count) {
    const auto scan = laser.Scan(pose, rng, 0.0);
    const auto local = builder.Build(scan, fitter.Fit(scan));
    if (local.status != perception::RegionStatus::kDegenerate) {
      out.poses.push_back(pose);
      out.regions.push_back(geometry::Transform(local.polygon, pose));
    }
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double heading = attempt < 20 ? pose.theta + turn(rng) : any(rng);
      const geometry::Vec2 next = pose.Translation() + 0.5 * geometry::Vec2(std::cos(heading),
                                                                            std::sin(heading));
      if (MoveInside(safe, pose.Translation(), next)) {
        pose = {next.x(), next.y(), geometry::NormalizeAngle(heading)};
        break;
      }
    }
  }
  return out;
}

}  // namespace fleetmap::map::testing
