#pragma once
// Model matching by the partial Hausdorff distance, paper section 3.3 (after Huttenlocher,
// Klanderman and Rucklidge 1993, the paper's reference [10]). A new scan's end points (robot
// frame) are aligned to model points (world frame: the points already mapped near the pose
// estimate, e.g. the previous scan(s) transformed by their poses) around an initial guess
// (odometry). The alignment minimises
//   H(T) = max(h(T(S), M), h(M_vis, T(S)))
// where h(P, Q) is the paper's MEAN partial distance (equation 3), h = mean over p in P of
// min over q in Q |p - q|, or optionally Huttenlocher's K-th ranked form (the K = f |P|
// smallest distance). M_vis holds the model points the scan should see from T: inside its
// range and field of view and not occluded by its returns (paper: "the region of the model").
//
// Truncation: each distance is min(|p - q|, max_correspondence_m). Without it, eq. 3 is
// dominated by the points that only one of the two scans could see (new rooms, doorways);
// with it, eq. 3 is recovered exactly whenever every point has a partner closer than the
// truncation, and otherwise each unmatched point adds a constant instead of pulling the
// alignment. It is the mean-form analogue of what the K-th ranked form does by rank.
//
// Search: coarse-to-fine. (1) An exhaustive search over (dx, dy, dtheta) inside the window
// around the guess (default 8 cm and 1 degree steps over +-0.3 m, +-8 degrees), scoring
// h(scan -> model) of a subsample of the scan on a truncated distance-transform grid of the
// model (exact distances from 4 cm cell centres; translations are whole-cell shifts); (2) the
// best distinct minima (up to `candidates`, within `candidate_margin` of the best) are refined
// by Gauss-Newton point-to-line steps (normals by PCA of the model points' neighbours, Cauchy
// weights, exact nearest neighbours), first on the subsample and then on every point;
// (3) each refined pose is scored by the exact two-sided H and the lowest wins.
// Measured (Release, one core): 0.7 ms median per match for a 180-beam Intel scan against the
// previous scan, 1.1 ms for a 360-beam FR079 scan.
// Accuracy on real logs (consecutive pairs, guess off by up to 0.2 m and 5 degrees): 2.2 cm
// (Intel) and 1.9 cm (FR079) median from the logged corrected poses, yet three matches
// (i-2 -> i-1 -> i against i-2 -> i) close their loop to 0.7 and 0.3 cm: most of the former is
// the logged poses' own error (evidence in tests/unit/perception/scan_matcher_test.cpp).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "shared/geometry/pose.hpp"

namespace fleetmap::perception {

// kMean: paper eq. 3. kRanked: Huttenlocher 1993, the K-th ranked distance, K = ceil(f |P|).
enum class HausdorffForm : std::uint8_t { kMean, kRanked };

struct ScanMatcherOptions {
  HausdorffForm form = HausdorffForm::kMean;
  double rank_fraction = 0.8;         // f of the K-th ranked form, in (0, 1]
  double max_correspondence_m = 0.3;  // truncation of every point distance
  double search_window_m = 0.3;       // +- around the guess in x and in y
  double search_window_rad = 8.0 * std::numbers::pi / 180.0;  // +- around the guess heading
  double angular_step_rad = 1.0 * std::numbers::pi / 180.0;   // coarse rotation step
  // Distance-transform cells. Grown automatically when the model's neighbourhood would need
  // more than max_grid_cells cells.
  double grid_resolution_m = 0.04;
  double translation_step_m = 0.08;   // coarse translation step, rounded to whole cells
  std::size_t max_grid_cells = 1'000'000;
  std::size_t coarse_max_points = 100;  // scan points (evenly strided) used by the coarse search
  std::size_t candidates = 3;           // distinct coarse minima that are refined...
  double candidate_margin = 0.25;       // ...when within (1 + margin) of the best coarse score
  std::size_t max_refine_iterations = 30;  // per stage (subsample, then all points)
  double refine_kernel_m = 0.03;        // Cauchy scale of the point-to-line residuals
  double normal_radius_m = 0.25;        // model neighbours used for a point's normal
  double inlier_distance_m = 0.1;       // a scan point this close to the model overlaps it
  double min_overlap = 0.3;             // refuse below this overlap fraction
  std::size_t min_points = 10;          // refuse scans or models with fewer finite points
  double occlusion_margin_m = 0.2;      // model points this far behind a return are hidden
  // Match with a guess covariance: the guess is a Gaussian prior on the pose, weighed against
  // point residuals of this standard deviation (metres). It stands for the model's error
  // (fitted lines, regions placed at earlier estimates), not only the laser's 1 cm, and the
  // residuals of neighbouring points are not independent: with 2 cm the prior weighed as
  // much as one of 180 points, and a scan of one wall slid along it (docs/benchmark.md,
  // problem 1; test ALoneWallLeavesThePositionAlongItToThePrior).
  double prior_residual_sigma_m = 0.05;
  // With a prior, refined candidates farther than this Mahalanobis distance from the guess are
  // not considered (0: all are); the best one within it wins.
  double prior_gate_sigmas = 4.0;
};

enum class MatchStatus : std::uint8_t {
  kOk,
  kTooFewPoints,         // the scan or the model has fewer than min_points finite points
  kInsufficientOverlap,  // even the best alignment overlaps less than min_overlap
  kNotConverged,         // refinement did not settle, or left the search window
};

const char* ToString(MatchStatus status);

// The two-sided partial Hausdorff distance at one pose (metres) and what it was computed on.
struct HausdorffScore {
  double score_m = 0.0;            // H = max of the two directions
  double scan_to_model_m = 0.0;    // h(T(S), M)
  double model_to_scan_m = 0.0;    // h(M_vis, T(S)); max_correspondence_m when M_vis is empty
  double overlap = 0.0;            // fraction of scan points within inlier_distance_m of M
  std::size_t scan_points = 0;     // finite scan points used
  std::size_t visible_model_points = 0;
};

struct MatchResult {
  MatchStatus status = MatchStatus::kTooFewPoints;
  geometry::Pose2 pose;             // corrected pose (the guess when refused before search)
  HausdorffScore score;             // at `pose`
  double confidence = 0.0;          // overlap * (1 - H / max_correspondence_m), in [0, 1]
  // Gauss-Newton covariance of (x, y, theta): sigma^2 (J^T W J)^-1 at the solution; zero
  // when not computed.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  std::size_t coarse_evaluations = 0;  // poses scored by the grid search
  std::size_t refine_iterations = 0;   // Gauss-Newton steps over all candidates
  bool ok() const { return status == MatchStatus::kOk; }
};

// Scan-to-model matcher (paper 3.3). Stateless apart from its options; Match is const and
// may run on several threads at once. Throws std::invalid_argument on invalid options or a
// non-finite guess; non-finite points are ignored.
class ScanMatcher {
 public:
  explicit ScanMatcher(ScanMatcherOptions options = {});

  // Aligns `scan_points` (robot frame) to `model_points` (world frame) near `guess`.
  MatchResult Match(const std::vector<geometry::Vec2>& scan_points,
                    const std::vector<geometry::Vec2>& model_points,
                    const geometry::Pose2& guess) const;

  // The same with the guess as a Gaussian prior of covariance `guess_covariance` (x, y, theta):
  // the refinement minimises the point-to-line error plus the prior's Mahalanobis term
  // (maximum a posteriori, as in Olson 2009's correlative matching with an odometry prior), so
  // a direction the scan does not constrain (a corridor's axis, a room seen by its side walls
  // only) stays at the guess instead of sliding. A covariance that is not positive definite
  // means no prior.
  MatchResult Match(const std::vector<geometry::Vec2>& scan_points,
                    const std::vector<geometry::Vec2>& model_points,
                    const geometry::Pose2& guess, const Eigen::Matrix3d& guess_covariance) const;

  // The exact two-sided partial Hausdorff distance of the scan placed at `pose` (no search).
  HausdorffScore Evaluate(const std::vector<geometry::Vec2>& scan_points,
                          const std::vector<geometry::Vec2>& model_points,
                          const geometry::Pose2& pose) const;

  const ScanMatcherOptions& options() const { return options_; }

 private:
  ScanMatcherOptions options_;
};

}  // namespace fleetmap::perception
