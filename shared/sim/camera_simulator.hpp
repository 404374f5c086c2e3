#pragma once
// Simulated camera for landmark identification (paper sections 3.1 and 5: a Sony EVI-30 on
// the Pioneer). For a pose it reports every world landmark inside the field of view and the
// range limit that is not occluded (a ray cast by the laser simulator from the camera to the
// landmark), each with a noisy bearing, a noisy feature vector and its apparent size through
// a pinhole camera, size_px = focal_px * size_m / range, so that perception recovers the range
// from the class's known size (range = focal_px * known_size / size_px).
#include <string>
#include <vector>

#include "shared/common/rng.hpp"
#include "shared/perception/landmark_classifier.hpp"
#include "shared/sim/laser_simulator.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::sim {

struct CameraOptions {
  double field_of_view_rad = 1.0471975511965976;  // 60 degrees, centred on the heading
  double max_range_m = 6.0;
  double min_range_m = 0.1;
  double focal_px = 500.0;
  double feature_noise_sigma = 0.05;      // per feature component, additive Gaussian
  double bearing_noise_sigma_rad = 0.01;  // additive Gaussian
  double size_noise_sigma_px = 0.5;       // additive Gaussian on the apparent size
  double min_size_px = 4.0;               // smaller objects are not detected
  // A landmark is visible when the ray to it hits nothing closer than its distance minus this
  // tolerance (posters sit on the wall they hang on; keep it below the wall thickness).
  double occlusion_tolerance_m = 0.05;
  // Classes whose landmarks are solid bodies seen from every side (their own footprint may be
  // an obstacle): the ray may stop size_m / 2 short of the centre.
  std::vector<std::string> solid_classes{"column"};
};

// Throws std::invalid_argument naming the first field out of range.
void Validate(const CameraOptions& options);

// Pinhole projection of an object of width `size_m` seen face-on at `range_m`: its apparent
// width in pixels (0 for a non-positive range).
double ApparentSizePx(double focal_px, double size_m, double range_m);

class CameraSimulator {
 public:
  // Keeps a copy of the world's landmarks and a reference to `laser` (which must outlive this
  // object) for occlusion tests. A landmark without features takes the mean of its class in
  // `classes`, when there is one (then its features are the class's typical appearance).
  CameraSimulator(const world::World& world, const LaserSimulator& laser,
                  CameraOptions options = {}, const std::vector<perception::LandmarkClass>& classes = {});

  // The detections from `pose` (camera at the robot's origin, looking along its heading),
  // ordered by landmark id. landmark_id carries the ground-truth id (a perfect data
  // association). Draws a fixed number of values per visible landmark from `rng`.
  std::vector<perception::LandmarkDetection> Detect(const geometry::Pose2& pose, Rng& rng) const;

  // Whether the landmark at index `i` of landmarks() is visible from `pose` (no noise).
  bool IsVisible(const geometry::Pose2& pose, std::size_t i) const;

  const std::vector<world::WorldLandmark>& landmarks() const { return landmarks_; }
  const CameraOptions& options() const { return options_; }

 private:
  bool IsSolid(const world::WorldLandmark& landmark) const;

  CameraOptions options_;
  const LaserSimulator* laser_;
  std::vector<world::WorldLandmark> landmarks_;
};

}  // namespace fleetmap::sim
