#include <cmath>
#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "shared/geometry/polygon_ops.hpp"
#include "shared/geometry/tiled_erosion.hpp"

namespace fleetmap::planner {

geometry::MultiPolygon ComputeSafeRegion(const geometry::MultiPolygon& explored,
                                         const SafeRegionOptions& options,
                                         geometry::ErosionTiles* tiles) {
  if (!std::isfinite(options.robot_radius_m) || options.robot_radius_m < 0.0)
    throw std::invalid_argument("ComputeSafeRegion: robot_radius_m must be finite and >= 0");
  if (!std::isfinite(options.margin_m) || options.margin_m < 0.0)
    throw std::invalid_argument("ComputeSafeRegion: margin_m must be finite and >= 0");
  const double erosion = options.robot_radius_m + options.margin_m;
  if (erosion == 0.0) return geometry::Union(explored);
  if (tiles != nullptr) return tiles->Erode(explored, erosion);
  return geometry::ErodeTiled(explored, erosion);
}

}  // namespace fleetmap::planner
