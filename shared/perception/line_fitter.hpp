#pragma once
// Line fitting of an ordered laser scan, paper section 3.2 (after Gonzalez-Banos et al. 1999):
// 1) cluster consecutive points whose spacing is similar (a gap breaks a cluster);
// 2) in each cluster use the error-free bearing: u = cos(theta)/sin(theta), v = 1/(r sin(theta)),
//    where a straight line is linear (v = a u + b), fit by least squares;
// 3) divide and conquer: split a cluster at its worst point until every piece fits a line;
// 4) back to Cartesian. Clusters with too few points are dropped (small objects, sensor errors).
// sin(theta) = 0 is avoided by evaluating each piece in a frame rotated so that its mean bearing
// is pi/2; a piece spanning more than max_piece_span_rad is split first. The least squares in
// (u, v) are weighted by (r sin(theta))^2, which makes each residual proportional to the point's
// perpendicular distance from the line. A piece is split at the interior point farthest from its
// chord (the classical iterative end-point split) or, when the chord fits, at the point farthest
// from the fitted line, while that distance exceeds split_distance_m.
// Returns closer than kMinUsableRangeM or farther than kMaxUsableRangeM are treated as no return.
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
  // Largest bearing span of one piece; keeps sin(theta) >= sin(15 deg) in the rotated frame.
  double max_piece_span_rad = 2.6179938779914944;  // 150 degrees
};

inline constexpr double kMinUsableRangeM = 1e-3;
inline constexpr double kMaxUsableRangeM = 1e5;

// A fitted wall segment: end points are the intersections of the least-squares line with the
// rays of the first and last supporting beams (the bearing is error free); when a ray meets the
// line far from its return (grazing incidence) the return's projection onto the line is used.
// first_index/last_index are beam indices in the scan; segment runs from the first to the last
// (counter-clockwise). In a full 360-degree scan a line may wrap: first_index > last_index.
struct FittedLine {
  geometry::Segment segment;
  std::size_t first_index = 0;
  std::size_t last_index = 0;
  std::size_t num_points = 0;
  double rms_residual_m = 0.0;  // RMS perpendicular distance of the supporting returns
};

// A run of consecutive returns (beam indices first..last inclusive, wrapping past the last beam
// in a full 360-degree scan) and its lines, in bearing order.
struct ScanCluster {
  std::size_t first_index = 0;
  std::size_t last_index = 0;
  std::vector<FittedLine> lines;
};

// kNoReturns: no usable return at all; kNoClusters: returns, but no cluster kept a line.
enum class FitStatus : std::uint8_t { kOk, kNoReturns, kNoClusters };

const char* ToString(FitStatus status);

struct LineFitResult {
  FitStatus status = FitStatus::kNoReturns;
  std::vector<ScanCluster> clusters;  // ordered by bearing; only clusters that kept lines
  std::size_t dropped_clusters = 0;
  std::size_t NumLines() const;
  double MeanRmsResidual() const;  // weighted by supporting points; 0 without lines
};

// True when the beams cover the whole circle (n * angle_increment is 2 pi within half a beam):
// the last beam then neighbours the first one.
bool IsFullCircle(const LaserScan& scan);

// Throws std::invalid_argument unless angle_min and angle_increment are finite, the increment is
// positive (when there are two beams or more) and the beams do not overlap past 2 pi.
void CheckScanGeometry(const LaserScan& scan);

// Fits lines to one scan (paper 3.2). Fit is const and thread-safe (per-thread scratch buffers);
// it never throws on range values (NaN, inf, negative are "no return") and never outputs NaN.
// The constructor throws std::invalid_argument on inconsistent options.
class LineFitter {
 public:
  explicit LineFitter(LineFitterOptions options = {});
  LineFitResult Fit(const LaserScan& scan) const;
  const LineFitterOptions& options() const { return options_; }

 private:
  LineFitterOptions options_;
};

}  // namespace fleetmap::perception
