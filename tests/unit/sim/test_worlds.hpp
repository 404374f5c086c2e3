#pragma once
// Small ground-truth worlds for the sensor simulator tests, built in code.
#include <cstdint>
#include <vector>

#include "shared/geometry/segment.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::sim::testing {

// A wall footprint: the rectangle of the given thickness around the segment a-b (CCW).
geometry::Polygon WallBox(const geometry::Vec2& a, const geometry::Vec2& b, double thickness);

// A square room with free interior [0, side]^2 and solid walls of `thickness` around it (one
// polygon whose hole is the room, the World convention for free pockets).
world::World SquareRoom(double side, double thickness = 0.1);

// A KTH-like floor (Aydemir et al. 2012 floors as box walls): rows x cols rooms of random
// sizes, every wall a 0.1 m thick box overlapping its neighbours at junctions, interior walls
// with 0.9 m door gaps, and a few square columns. Deterministic for a seed.
world::World RandomFloor(int rows, int cols, std::uint64_t seed);

// The reference: minimum of geometry::RayHit over every segment, capped at max_range.
double BruteForceCast(const std::vector<geometry::Segment>& segments, const geometry::Vec2& origin,
                      double bearing_rad, double max_range);

}  // namespace fleetmap::sim::testing
