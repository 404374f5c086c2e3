#pragma once
// The ground-truth side of an exploration run (issue 3, section 4): the world W, the simulated
// laser, camera and wheel odometry, and the robot's TRUE pose. Nothing here is visible to the
// agent except what a sensor reports: a scan and camera detections taken at the true pose,
// and noisy odometry readings of the true motions (sim/odometry_simulator.hpp).
#include <cstdint>
#include <memory>
#include <vector>

#include "shared/common/rng.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/sim/camera_simulator.hpp"
#include "shared/sim/laser_simulator.hpp"
#include "shared/sim/odometry_simulator.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::exploration {

// What one sensing operation at the true pose delivers to the agent.
struct RawPerception {
  perception::LaserScan scan;
  std::vector<perception::LandmarkDetection> detections;
};

// One executed motion: the true poses before and after, and the odometry reading of it.
struct TrueMotion {
  geometry::Pose2 from;
  geometry::Pose2 to;
  sim::OdometryReading reading;
  double distance_m = 0.0;  // true |translation|
  double rotation_rad = 0.0;  // true |rot1| + |rot2|
};

// The true robot in the world W with its sensors (ground truth only).
class SimulatedRobot {
 public:
  // `seed` seeds the laser, camera and odometry streams separately (fleetmap::MakeRng).
  // The odometry variances are the configuration's times `odometry_noise_scale` (0: the
  // readings equal the true motions).
  SimulatedRobot(const world::World& world, const config::SensorConfig& sensors,
                 const geometry::Pose2& start, std::uint64_t seed, double odometry_noise_scale);

  // TAKE_PERCEPTION's sensors: a laser sweep and the camera's detections at the true pose.
  RawPerception Perceive();

  // Executes the motion the agent commanded (rot1, trans, rot2 in the frame of the true
  // pose, as a differential-drive robot does) and reports it with its odometry reading.
  TrueMotion Execute(const sim::OdometryMotion& command);

  const geometry::Pose2& true_pose() const { return true_pose_; }
  const world::World& world() const { return world_; }
  const sim::LaserSimulator& laser() const { return *laser_; }
  double stamp() const { return stamp_; }
  void AdvanceClock(double seconds) { stamp_ += seconds; }

 private:
  const world::World& world_;
  config::SensorConfig sensors_;
  std::unique_ptr<sim::LaserSimulator> laser_;
  std::unique_ptr<sim::CameraSimulator> camera_;
  sim::OdometrySimulator odometry_;
  geometry::Pose2 true_pose_;
  Rng laser_rng_;
  Rng camera_rng_;
  Rng odometry_rng_;
  double stamp_ = 0.0;
};

}  // namespace fleetmap::exploration
