#pragma once
// One sensing operation of a robot agent (ARCHITECTURE.md data flow; paper sections 3.1-3.3):
// laser scan -> line fitting -> labelled local region (robot frame) -> partial-Hausdorff
// matching against the agent's recent points around the odometry estimate -> corrected pose
// -> VisibilityRegion in the world frame with the landmarks seen and the corner count N_e.
// Pure core: no I/O, no DDS; the DDS node (issue 4) and `fleetmap explore` drive it.
#include <cstdint>
#include <vector>

#include "robot_agent/core/local_point_model.hpp"
#include "shared/messages/messages.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "shared/perception/scan_matcher.hpp"

namespace fleetmap::agent {

struct PerceptionPipelineOptions {
  perception::LineFitterOptions fit;
  perception::LocalRegionOptions region;
  perception::ScanMatcherOptions match;
  bool matching_enabled = true;
  std::size_t model_scans = 3;      // previous perceptions kept as the matching model
  double min_match_confidence = 0.3;  // below: the correction is refused, odometry kept
  // A correction must lower the two-sided partial Hausdorff distance of the odometry guess by
  // at least this (metres); otherwise the guess is as good an explanation and is kept. This
  // refuses corrections along ambiguous corridors that only trade one alignment for another.
  double min_score_improvement_m = 0.002;
  // Position variance (m^2) added per perception when matching is refused or off; the
  // heading variance grows by the same number in rad^2.
  double unmatched_variance = 0.01;
};

// Everything one sensing operation produced, for the agent, tests and figures.
struct PerceptionResult {
  perception::LineFitResult fit;
  perception::LocalRegion local;
  perception::MatchResult match;
  bool match_attempted = false;
  bool match_accepted = false;
  geometry::Pose2 odometry_estimate;  // the pose the agent believed before matching
  messages::VisibilityRegion region;  // world frame, pose corrected when accepted
};

class PerceptionPipeline {
 public:
  PerceptionPipeline(std::uint32_t robot_id, PerceptionPipelineOptions options = {});

  // Processes one scan taken at `estimate` (the agent's odometry-integrated belief, with its
  // covariance). Landmark observations carry range and bearing; their world positions are
  // recomputed from the corrected pose. The sequence number increases by one per call.
  PerceptionResult Process(const perception::LaserScan& scan,
                           const messages::PoseWithCovariance& estimate,
                           std::vector<messages::LandmarkObservation> landmarks = {});

  const LocalPointModel& model() const { return model_; }
  std::uint64_t next_sequence() const { return sequence_; }

 private:
  bool TryMatch(const std::vector<geometry::Vec2>& points, PerceptionResult& result) const;

  std::uint32_t robot_id_;
  PerceptionPipelineOptions options_;
  perception::LineFitter fitter_;
  perception::LocalRegionBuilder region_builder_;
  perception::ScanMatcher matcher_;
  LocalPointModel model_;
  std::uint64_t sequence_ = 0;
};

}  // namespace fleetmap::agent
