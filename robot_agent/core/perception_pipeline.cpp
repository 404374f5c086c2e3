#include "robot_agent/core/perception_pipeline.hpp"

#include <cmath>

namespace fleetmap::agent {

namespace {

// Copies the matcher's 3x3 covariance into the message, or grows the prior one.
std::array<double, 9> PosteriorCovariance(const PerceptionResult& r, double unmatched_variance,
                                          const std::array<double, 9>& prior) {
  std::array<double, 9> out = prior;
  if (r.match_accepted) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[std::size_t(3 * i + j)] = r.match.covariance(i, j);
    return out;
  }
  out[0] += unmatched_variance;
  out[4] += unmatched_variance;
  out[8] += unmatched_variance;
  return out;
}

void PlaceLandmarks(const geometry::Pose2& pose,
                    std::vector<messages::LandmarkObservation>& landmarks) {
  for (auto& l : landmarks) {
    const double a = pose.theta + l.bearing_rad;
    l.position = pose.Translation() + l.range_m * geometry::Vec2(std::cos(a), std::sin(a));
  }
}

}  // namespace

PerceptionPipeline::PerceptionPipeline(std::uint32_t robot_id, PerceptionPipelineOptions options)
    : robot_id_(robot_id),
      options_(options),
      fitter_(options.fit),
      region_builder_(options.region),
      matcher_(options.match),
      model_(options.model_scans) {}

bool PerceptionPipeline::TryMatch(const std::vector<geometry::Vec2>& points,
                                  PerceptionResult& result) const {
  if (!options_.matching_enabled || model_.Empty()) return false;
  result.match_attempted = true;
  const std::vector<geometry::Vec2> model = model_.Points();
  result.match = matcher_.Match(points, model, result.odometry_estimate);
  if (!result.match.ok() || result.match.confidence < options_.min_match_confidence) return false;
  const double guess_score = matcher_.Evaluate(points, model, result.odometry_estimate).score_m;
  return result.match.score.score_m <= guess_score - options_.min_score_improvement_m;
}

PerceptionResult PerceptionPipeline::Process(const perception::LaserScan& scan,
                                             const messages::PoseWithCovariance& estimate,
                                             std::vector<messages::LandmarkObservation> landmarks) {
  PerceptionResult result;
  result.odometry_estimate = estimate.pose;
  result.fit = fitter_.Fit(scan);
  result.local = region_builder_.Build(scan, result.fit);

  const std::vector<geometry::Vec2> points = scan.ReturnPoints();
  result.match_accepted = TryMatch(points, result);
  const geometry::Pose2 pose = result.match_accepted ? result.match.pose : estimate.pose;
  model_.Add(points, pose);

  auto& region = result.region;
  region.robot_id = robot_id_;
  region.sequence = sequence_++;
  region.stamp = scan.stamp;
  region.pose.pose = pose;
  region.pose.covariance =
      PosteriorCovariance(result, options_.unmatched_variance, estimate.covariance);
  if (result.local.status != perception::RegionStatus::kDegenerate)
    region.region = geometry::Transform(result.local.polygon, pose);
  PlaceLandmarks(pose, landmarks);
  region.landmarks = std::move(landmarks);
  region.corners = static_cast<std::uint32_t>(result.local.corners);
  region.end_points = static_cast<std::uint32_t>(result.local.end_points);
  return result;
}

}  // namespace fleetmap::agent
