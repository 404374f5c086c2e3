#include "shared/sim/laser_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace fleetmap::sim {
namespace {

void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("LaserSimOptions: ") + what);
}

}  // namespace

void Validate(const LaserSimOptions& o) {
  Require(o.num_beams >= 2, "num_beams must be >= 2");
  Require(o.field_of_view_rad > 0.0 && o.field_of_view_rad <= 2.0 * std::numbers::pi + 1e-12,
          "field_of_view_rad must be in (0, 2 pi]");
  Require(std::isfinite(o.range_max) && o.range_max > 0.0, "range_max must be > 0 and finite");
  Require(o.range_min >= 0.0 && o.range_min < o.range_max, "range_min must be in [0, range_max)");
  Require(std::isfinite(o.range_noise_sigma_m) && o.range_noise_sigma_m >= 0.0,
          "range_noise_sigma_m must be >= 0");
  Require(o.dropout_probability >= 0.0 && o.dropout_probability <= 1.0,
          "dropout_probability must be in [0, 1]");
  Require(std::isfinite(o.grid_cell_m) && o.grid_cell_m >= 0.0, "grid_cell_m must be >= 0");
}

LaserSimulator::LaserSimulator(const world::World& world, LaserSimOptions options)
    : LaserSimulator(world.Segments(), options) {}

LaserSimulator::LaserSimulator(std::vector<geometry::Segment> segments, LaserSimOptions options)
    : options_((Validate(options), options)), grid_(std::move(segments), options.grid_cell_m) {}

perception::LaserScan LaserSimulator::EmptyScan(double stamp) const {
  perception::LaserScan scan;
  const double fov = options_.field_of_view_rad;
  const bool full_circle = fov >= 2.0 * std::numbers::pi - 1e-9;
  const double n = double(options_.num_beams);
  scan.angle_min = -0.5 * fov;
  scan.angle_increment = full_circle ? fov / n : fov / (n - 1.0);
  scan.range_min = options_.range_min;
  scan.range_max = options_.range_max;
  scan.stamp = stamp;
  return scan;
}

perception::LaserScan LaserSimulator::Scan(const geometry::Pose2& pose, Rng& rng,
                                           double stamp) const {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    throw std::invalid_argument("LaserSimulator::Scan: non-finite pose");
  perception::LaserScan scan = EmptyScan(stamp);
  scan.ranges.resize(options_.num_beams);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const geometry::Vec2 origin = pose.Translation();
  for (std::size_t i = 0; i < options_.num_beams; ++i) {
    const double r = CastRay(origin, pose.theta + scan.Angle(i), options_.range_max);
    const double u = uniform(rng);
    const double g = gauss(rng);
    if (r >= options_.range_max || u < options_.dropout_probability) {
      scan.ranges[i] = options_.range_max;
    } else {
      scan.ranges[i] =
          std::clamp(r + options_.range_noise_sigma_m * g, options_.range_min, options_.range_max);
    }
  }
  return scan;
}

double LaserSimulator::CastRay(const geometry::Vec2& origin, double bearing_rad,
                               double max_range) const {
  if (!std::isfinite(bearing_rad))
    throw std::invalid_argument("LaserSimulator::CastRay: non-finite bearing");
  return grid_.CastRay(origin, {std::cos(bearing_rad), std::sin(bearing_rad)}, max_range);
}

}  // namespace fleetmap::sim
