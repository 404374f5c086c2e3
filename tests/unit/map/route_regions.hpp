#pragma once
// Test input for the union map: labelled visibility regions taken along a random route
// through a KTH floor plan (Aydemir et al., IROS 2012, config/worlds/kth), built with the
// real pipeline: simulated laser -> line fitter -> local region -> world frame.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::map::testing {

struct RouteRegions {
  world::World world;
  std::vector<geometry::Pose2> poses;
  std::vector<geometry::LabelledPolygon> regions;  // world frame, one per pose
};

// `count` regions along a seeded random walk (0.5 m steps, kept 0.3 m from obstacles) through
// the world file `path` (relative to the source tree), 181-beam 180-degree laser, 8 m range,
// 1 cm noise.
RouteRegions MakeRouteRegions(const char* path, std::size_t count, std::uint64_t seed);

}  // namespace fleetmap::map::testing
