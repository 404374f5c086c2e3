#pragma once
// The ground-truth space a robot can reach, the denominator of every coverage figure
// (ARCHITECTURE.md "Metrics": free space bounded by the plan's bounding box, reachable from
// the start poses by a disc of the robot radius), and a seeded picker of start poses.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/geometry/polygon.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::world {

// Extra clearance beyond the robot radius that PickStartPoses keeps from every obstacle.
inline constexpr double kStartClearanceMarginM = 0.05;

// World bounds minus the union of the obstacles. Throws std::invalid_argument when the world
// has empty bounds.
geometry::MultiPolygon FreeSpace(const World& world);

// Free space reachable by a disc of `robot_radius` whose centre starts at one of `starts`:
// erode the free space by the radius, keep the connected components that contain a start,
// dilate them back by the radius and clip to the free space (a morphological opening
// restricted to the starts' components). A start closer than the radius to an obstacle lies
// in no component and contributes nothing. Throws std::invalid_argument for a negative or
// non-finite radius or empty bounds.
geometry::MultiPolygon ReachableFreeSpace(const World& world,
                                          const std::vector<geometry::Pose2>& starts,
                                          double robot_radius);

// The component of the free space eroded by robot_radius + kStartClearanceMarginM that
// PickStartPoses draws from: the largest one that does not reach the border of the bounds
// (the inside of a building, not the yard between the building and its bounding box), or the
// largest one of all when every component reaches the border (e.g. a building whose outer
// wall has a gap). Empty when nothing is left after erosion.
geometry::Polygon StartRegion(const World& world, double robot_radius);

// `count` start poses drawn uniformly (seeded with fleetmap::MakeRng(seed)) from
// StartRegion(world, robot_radius), each at least min_separation_m from the others, headings
// uniform in [-pi, pi). The same seed gives the same poses. Returns fewer than `count` only
// when 200 * count + 2000 draws did not find enough separated poses (the region is too small
// for the separation) or the region is empty. Callers use World::start_poses instead when a
// world has them. Throws std::invalid_argument on a negative radius or separation.
std::vector<geometry::Pose2> PickStartPoses(const World& world, std::size_t count,
                                            double robot_radius, std::uint64_t seed,
                                            double min_separation_m = 1.0);

}  // namespace fleetmap::world
