#pragma once
// Simulated 2D laser range finder against a ground-truth world: the sim backend's stand-in
// for the paper's SICK LMS on a Pioneer (section 5: time of flight, 180 degrees). Each beam is
// an exact first-hit ray cast against every obstacle edge (World::Segments()) through a
// uniform grid (SegmentGrid), then Gaussian range noise and random dropouts are applied.
#include <cstddef>
#include <numbers>

#include "shared/common/rng.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/sim/segment_grid.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::sim {

struct LaserSimOptions {
  std::size_t num_beams = 181;                   // >= 2
  double field_of_view_rad = std::numbers::pi;  // (0, 2 pi], centred on the heading
  double range_max = 8.0;                        // beyond: no return (reads range_max)
  double range_min = 0.02;                       // readings are clamped up to it
  double range_noise_sigma_m = 0.01;             // standard deviation of additive noise
  double dropout_probability = 0.0;              // chance that a beam gives no return
  double grid_cell_m = 0.0;                      // ray-cast grid cell; 0 picks one
};

// Throws std::invalid_argument naming the first field out of range.
void Validate(const LaserSimOptions& options);

class LaserSimulator {
 public:
  // Indexes World::Segments(); the world itself is not kept.
  explicit LaserSimulator(const world::World& world, LaserSimOptions options = {});
  // For callers that already hold the obstacle edges (tests, other sensors).
  LaserSimulator(std::vector<geometry::Segment> segments, LaserSimOptions options);

  // One sweep from `pose` (sensor at the robot's origin, looking along its heading). Beams
  // run counter-clockwise from -fov/2; with a full 360-degree field of view the last beam
  // stops one increment short of the first. A beam with no hit within range_max, or dropped
  // out, reads exactly range_max; otherwise the true range plus N(0, sigma^2), clamped to
  // [range_min, range_max]. Draws two numbers per beam from `rng` whatever happens, so that
  // scans stay reproducible from the seed.
  perception::LaserScan Scan(const geometry::Pose2& pose, Rng& rng, double stamp) const;

  // Noise-free distance from `origin` along the world-frame direction `bearing_rad` to the
  // first obstacle edge, or `max_range` when there is none closer.
  double CastRay(const geometry::Vec2& origin, double bearing_rad, double max_range) const;

  // The beam geometry Scan() uses (angle_min, angle_increment, range limits; no ranges).
  perception::LaserScan EmptyScan(double stamp) const;

  const LaserSimOptions& options() const { return options_; }
  const SegmentGrid& grid() const { return grid_; }

 private:
  LaserSimOptions options_;
  SegmentGrid grid_;
};

}  // namespace fleetmap::sim
