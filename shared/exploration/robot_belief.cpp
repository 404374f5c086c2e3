#include "shared/exploration/robot_belief.hpp"

#include <cmath>

namespace fleetmap::exploration {

namespace {

agent::PerceptionPipelineOptions WithSensors(agent::PerceptionPipelineOptions options,
                                             const config::SensorConfig& sensors) {
  options.fit = sensors.line_fitter;
  options.region = sensors.local_region;
  return options;
}

// Odometry variance added per metre and per radian to the estimate's covariance.
constexpr double kVariancePerMetre = 0.01;
constexpr double kVariancePerRadian = 0.01;

}  // namespace

RobotBelief::RobotBelief(std::uint32_t robot_id, const config::SensorConfig& sensors,
                         agent::PerceptionPipelineOptions pipeline,
                         planner::UncertaintyOptions gamma, const geometry::Pose2& start_estimate)
    : focal_px_(sensors.camera.focal_px),
      pipeline_(robot_id, WithSensors(pipeline, sensors)),
      gamma_(gamma) {
  if (!sensors.landmark_classes.empty())
    classifier_.emplace(sensors.landmark_classes, sensors.classifier);
  estimate_.pose = start_estimate;
}

BeliefPerception RobotBelief::Perceive(const RawPerception& raw) {
  std::vector<messages::LandmarkObservation> observations;
  if (classifier_) {
    for (const perception::LandmarkDetection& d : raw.detections) {
      perception::ObservationResult r =
          perception::MakeObservation(*classifier_, d, estimate_.pose, focal_px_);
      if (r.observation) observations.push_back(std::move(*r.observation));
    }
  }
  BeliefPerception out;
  out.landmarks_identified = observations.size();
  out.result = pipeline_.Process(raw.scan, estimate_, std::move(observations));
  if (out.result.match_attempted) ++matches_attempted_;
  if (out.result.match_accepted) {
    ++matches_accepted_;
    gamma_.OnScanMatchAccepted();
  }
  estimate_ = out.result.region.pose;
  return out;
}

void RobotBelief::ApplyOdometry(const sim::OdometryReading& reading) {
  estimate_.pose = estimate_.pose.Compose(reading.increment);
  estimate_.pose.theta = geometry::NormalizeAngle(estimate_.pose.theta);
  const double d = std::abs(reading.motion.trans);
  const double r = std::abs(reading.motion.rot1) + std::abs(reading.motion.rot2);
  estimate_.covariance[0] += kVariancePerMetre * d;
  estimate_.covariance[4] += kVariancePerMetre * d;
  estimate_.covariance[8] += kVariancePerRadian * r;
  gamma_.Move(d, r);
}

}  // namespace fleetmap::exploration
