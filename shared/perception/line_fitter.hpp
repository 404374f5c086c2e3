#pragma once
// Line fitting of an ordered laser scan, paper section 3.2 (after Gonzalez-Banos et al. 1999):
// 1) cluster consecutive points whose spacing is similar (a gap breaks a cluster);
// 2) in each cluster use the error-free bearing: u = cos(theta)/sin(theta), v = 1/(r sin(theta)),
//    where a straight line is linear (v = a u + b), fit by least squares;
// 3) divide and conquer: split a cluster at its worst point until every piece fits a line;
// 4) back to Cartesian. Clusters with too few points are dropped (small objects, sensor errors).
// sin(theta) = 0 is avoided by evaluating each cluster in a frame rotated to its mean bearing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shared/geometry/segment.hpp"
#include "shared/perception/laser_scan.hpp"

namespace fleetmap::perception {

struct LineFitterOptions {
  // Consecutive returns farther apart than max(cluster_gap_m, cluster_gap_ratio * r *
  // angle_increment) start a new cluster.
  double cluster_gap_m = 0.25;
  double cluster_gap_ratio = 6.0;
  // Clusters with fewer returns are dropped (paper: "a stand alone point or very few points").
  std::size_t min_cluster_points = 4;
  // A piece is split while its worst point lies farther than this from the fitted line.
  double split_distance_m = 0.05;
  // Lines supported by fewer points than this are dropped after splitting.
  std::size_t min_line_points = 3;
};

// A fitted wall segment: end points are the projections of the first and last supporting
// returns onto the least-squares line. first_index/last_index are beam indices in the scan.
struct FittedLine {
  geometry::Segment segment;
  std::size_t first_index = 0;
  std::size_t last_index = 0;
  std::size_t num_points = 0;
  double rms_residual_m = 0.0;  // RMS perpendicular distance of the supporting returns
};

// A run of consecutive returns (beam indices first..last inclusive) and its lines, in order.
struct ScanCluster {
  std::size_t first_index = 0;
  std::size_t last_index = 0;
  std::vector<FittedLine> lines;
};

enum class FitStatus : std::uint8_t { kOk, kNoReturns, kNoClusters };

struct LineFitResult {
  FitStatus status = FitStatus::kNoReturns;
  std::vector<ScanCluster> clusters;  // ordered by bearing; only clusters that kept lines
  std::size_t dropped_clusters = 0;
  std::size_t NumLines() const;
  double MeanRmsResidual() const;  // weighted by supporting points
};

class LineFitter {
 public:
  explicit LineFitter(LineFitterOptions options = {});
  LineFitResult Fit(const LaserScan& scan) const;
  const LineFitterOptions& options() const { return options_; }

 private:
  LineFitterOptions options_;
};

}  // namespace fleetmap::perception
