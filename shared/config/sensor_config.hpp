#pragma once
// The sensor configuration of one robot: the simulated laser, odometry and camera, the landmark
// class database with the identification threshold (paper 3.1), and the options of line
// fitting and local region building (paper 3.2). The only place YAML becomes these options
// (STYLE.md "Options"); the format is documented in config/README.md. Every section and key is
// optional (the options structs hold the defaults); unknown keys are errors; angles are given
// as `<name>_rad` or `<name>_deg`.
// Errors: fleetmap::InputError for unreadable files, YAML syntax, wrong types and unknown keys
// ("<file>:<line>: <key path>: <message>"); fleetmap::ConfigError for values out of range
// ("<file>: <key path>: must be >= 2, got 1").
#include <optional>
#include <string>
#include <vector>

#include "shared/perception/landmark_classifier.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "shared/sim/camera_simulator.hpp"
#include "shared/sim/laser_simulator.hpp"
#include "shared/sim/odometry_simulator.hpp"

namespace fleetmap::config {

// The robot's body as the planner needs it (section `robot`). Unset values keep the planner's
// defaults (exploration::ExplorationOptions).
struct RobotBodyConfig {
  // Clearance the safe region C_r- keeps beyond the robot radius (ExplorationOptions::margin_m).
  std::optional<double> safety_margin_m;
  // The smaller margin a decision that found nothing is tried again with
  // (ExplorationOptions::narrow_margin_m); negative: no retry.
  std::optional<double> narrow_margin_m;
};

struct SensorConfig {
  RobotBodyConfig robot;
  sim::LaserSimOptions laser;
  sim::OdometryOptions odometry;
  sim::CameraOptions camera;
  // Empty when the file names no classes: the robot then identifies no landmarks.
  std::vector<perception::LandmarkClass> landmark_classes;
  perception::LandmarkClassifierOptions classifier;
  perception::LineFitterOptions line_fitter;
  perception::LocalRegionOptions local_region;
};

// Reads `path`; a relative `landmarks.classes_file` is resolved against the file's folder.
SensorConfig LoadSensorConfig(const std::string& path);
// `source` names the text in errors and anchors a relative classes_file (its folder).
SensorConfig ParseSensorConfig(const std::string& yaml_text, const std::string& source);

}  // namespace fleetmap::config
