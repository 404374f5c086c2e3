#include "shared/exploration/simulated_robot.hpp"

#include <cmath>

namespace fleetmap::exploration {

namespace {

constexpr std::uint64_t kLaserStream = 11;
constexpr std::uint64_t kCameraStream = 12;
constexpr std::uint64_t kOdometryStream = 13;

sim::OdometryOptions NoiseOf(const config::SensorConfig& sensors, double scale) {
  const sim::OdometryOptions& o = sensors.odometry;
  return {scale * o.alpha1, scale * o.alpha2, scale * o.alpha3, scale * o.alpha4};
}

}  // namespace

SimulatedRobot::SimulatedRobot(const world::World& world, const config::SensorConfig& sensors,
                               const geometry::Pose2& start, std::uint64_t seed,
                               double odometry_noise_scale)
    : world_(world),
      sensors_(sensors),
      laser_(std::make_unique<sim::LaserSimulator>(world, sensors.laser)),
      odometry_(NoiseOf(sensors, odometry_noise_scale), start),
      true_pose_(start),
      laser_rng_(MakeRng(seed, kLaserStream)),
      camera_rng_(MakeRng(seed, kCameraStream)),
      odometry_rng_(MakeRng(seed, kOdometryStream)) {
  camera_ = std::make_unique<sim::CameraSimulator>(world, *laser_, sensors.camera,
                                                   sensors.landmark_classes);
}

RawPerception SimulatedRobot::Perceive() {
  RawPerception out;
  out.scan = laser_->Scan(true_pose_, laser_rng_, stamp_);
  out.detections = camera_->Detect(true_pose_, camera_rng_);
  return out;
}

TrueMotion SimulatedRobot::Execute(const sim::OdometryMotion& command) {
  TrueMotion m;
  m.from = true_pose_;
  m.to = true_pose_.Compose(command.AsPose());
  m.to.theta = geometry::NormalizeAngle(m.to.theta);
  m.reading = odometry_.Move(m.from, m.to, odometry_rng_);
  m.distance_m = std::abs(command.trans);
  m.rotation_rad = std::abs(command.rot1) + std::abs(command.rot2);
  true_pose_ = m.to;
  return m;
}

}  // namespace fleetmap::exploration
