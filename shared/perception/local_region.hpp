#pragma once
// The local visibility region of one laser scan, paper section 3.2: fitted lines are FULL
// edges; the segments joining consecutive clusters, the range-limit boundary (polygonised
// arcs where no return came back) and the sides of a limited field of view are FREE edges.
// The result is a simple counter-clockwise polygon in the robot frame, one label per edge.
// Boundary, in bearing order: for a limited field of view the robot origin, then per beam
// either the fitted line covering it (FULL; cut at the range limit, beyond which it becomes
// FREE arc), or the beam's own free range (FREE), at most the trusted range (TrustedRange): its
// return when it was dropped by the fitter (small objects keep the region conservative), the
// trusted range when nothing came back (polygonised arcs), a centimetre for an invalid
// too-short reading. Neighbouring lines of one
// cluster meet at their intersection (a FULL corner) when it lies between their rays; every
// other join is FREE, and turns at the nearer range across a depth step (depth_step_m). Line
// end points are placed on their beam rays, so the polygon is star-shaped from the origin and
// simple by construction (and checked with Validate).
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
  // A region whose vertices all lie this close to the robot is kDegenerate (nothing usable).
  double min_region_radius_m = 0.05;
  // Where neighbouring boundary vertices joined by a FREE edge differ in range by more than
  // this (a depth step: a wall's end, a door jamb), the boundary turns at the nearer range onto
  // the farther vertex's ray instead of cutting straight across. Neither beam saw the wedge
  // beyond the nearer return, and a wall seen end-on lies in it (docs/benchmark.md, problem 2).
  // 0: the straight chord.
  double depth_step_m = 0.05;
  // The thinnest obstacle the region must not claim free (metres). Beams angle_increment
  // apart leave a gap of range x angle_increment between them, and an obstacle thinner than
  // that (a 0.1 m wall seen end-on beyond 5.7 m with 1 degree beams) can lie unseen between
  // two beams: free space that no fitted line bounds (range-limit arcs, dropped returns) is
  // trusted only to min_obstacle_width_m / angle_increment (and the range limit); fitted lines
  // keep their range. The union map only grows, so free space claimed over a wall would stay
  // free (docs/benchmark.md, problem 9). 0: off.
  double min_obstacle_width_m = 0.1;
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
  // Junctions of consecutive lines of one cluster turning by more than corner_min_angle_rad,
  // inside the range limit (paper N_e).
  std::size_t corners = 0;
  // FULL edge ends next to a FREE edge: the label changes around the ring (paper N_e).
  std::size_t end_points = 0;
};

// The range up to which a region of `scan` claims free space no fitted line bounds: the range
// limit (the scan's range_max when 0), and at most min_obstacle_width_m / angle_increment.
double TrustedRange(const LaserScan& scan, const LocalRegionOptions& options);

// Builds the local region of a scan from its line fit (paper 3.2). Throws std::invalid_argument
// on bad options, bad scan geometry (CheckScanGeometry), a non-finite range limit, or a fit that
// does not belong to the scan (beam indices outside it or out of bearing order). Thread-safe.
class LocalRegionBuilder {
 public:
  explicit LocalRegionBuilder(LocalRegionOptions options = {});
  LocalRegion Build(const LaserScan& scan, const LineFitResult& fit) const;

 private:
  LocalRegionOptions options_;
};

}  // namespace fleetmap::perception
