#pragma once
// The local visibility region of one laser scan, paper section 3.2: fitted lines are FULL
// edges; the segments joining consecutive clusters, the range-limit boundary (polygonised
// arcs where no return came back) and the sides of a limited field of view are FREE edges.
// The result is a simple counter-clockwise polygon in the robot frame, one label per edge.
#include <cstddef>
#include <cstdint>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/perception/line_fitter.hpp"

namespace fleetmap::perception {

struct LocalRegionOptions {
  // Free space is trusted only this far (metres); 0 means the scan's range_max.
  double range_limit_m = 0.0;
  // Largest angle spanned by one polygon edge of a range-limit arc.
  double arc_step_rad = 0.0872664626;  // 5 degrees
  // Consecutive fitted lines meeting at more than this turn count as a corner (N_e).
  double corner_min_angle_rad = 0.5235987756;  // 30 degrees
};

enum class RegionStatus : std::uint8_t {
  kOk,
  kNoReturns,   // every beam at max range: the region is the range-limit sector, all FREE
  kDegenerate,  // nothing usable (e.g. the robot against a wall): polygon is empty
};

const char* ToString(RegionStatus status);

struct LocalRegion {
  RegionStatus status = RegionStatus::kDegenerate;
  geometry::LabelledPolygon polygon;  // robot frame
  std::size_t corners = 0;            // junctions of consecutive fitted lines (paper N_e)
  std::size_t end_points = 0;         // fitted-line ends next to a FREE edge (paper N_e)
};

class LocalRegionBuilder {
 public:
  explicit LocalRegionBuilder(LocalRegionOptions options = {});
  LocalRegion Build(const LaserScan& scan, const LineFitResult& fit) const;

 private:
  LocalRegionOptions options_;
};

}  // namespace fleetmap::perception
