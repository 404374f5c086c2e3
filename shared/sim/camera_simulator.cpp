#include "shared/sim/camera_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace fleetmap::sim {
namespace {

void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("CameraOptions: ") + what);
}

bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

double ApparentSizePx(double focal_px, double size_m, double range_m) {
  return range_m > 0.0 ? focal_px * size_m / range_m : 0.0;
}

void Validate(const CameraOptions& o) {
  Require(o.field_of_view_rad > 0.0 && o.field_of_view_rad <= 2.0 * std::numbers::pi + 1e-12,
          "field_of_view_rad must be in (0, 2 pi]");
  Require(std::isfinite(o.max_range_m) && o.max_range_m > 0.0, "max_range_m must be > 0");
  Require(NonNegative(o.min_range_m) && o.min_range_m < o.max_range_m,
          "min_range_m must be in [0, max_range_m)");
  Require(std::isfinite(o.focal_px) && o.focal_px > 0.0, "focal_px must be > 0");
  Require(NonNegative(o.feature_noise_sigma), "feature_noise_sigma must be >= 0");
  Require(NonNegative(o.bearing_noise_sigma_rad), "bearing_noise_sigma_rad must be >= 0");
  Require(NonNegative(o.size_noise_sigma_px), "size_noise_sigma_px must be >= 0");
  Require(NonNegative(o.min_size_px), "min_size_px must be >= 0");
  Require(NonNegative(o.occlusion_tolerance_m), "occlusion_tolerance_m must be >= 0");
}

CameraSimulator::CameraSimulator(const world::World& world, const LaserSimulator& laser,
                                 CameraOptions options,
                                 const std::vector<perception::LandmarkClass>& classes)
    : options_(std::move(options)), laser_(&laser), landmarks_(world.landmarks) {
  Validate(options_);
  for (world::WorldLandmark& l : landmarks_) {
    if (!std::isfinite(l.pose.x) || !std::isfinite(l.pose.y) || !(l.size_m > 0.0))
      throw std::invalid_argument("CameraSimulator: landmark " + std::to_string(l.id) +
                                  " has a non-finite position or a size <= 0");
    if (!l.features.empty()) continue;
    for (const perception::LandmarkClass& c : classes)
      if (c.name == l.class_name) l.features.assign(c.mean.data(), c.mean.data() + c.mean.size());
  }
  std::sort(landmarks_.begin(), landmarks_.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });
}

bool CameraSimulator::IsSolid(const world::WorldLandmark& landmark) const {
  const auto& s = options_.solid_classes;
  return std::find(s.begin(), s.end(), landmark.class_name) != s.end();
}

bool CameraSimulator::IsVisible(const geometry::Pose2& pose, std::size_t i) const {
  const world::WorldLandmark& l = landmarks_.at(i);
  const geometry::Vec2 to = l.pose.Translation() - pose.Translation();
  const double range = to.norm();
  if (range < options_.min_range_m || range > options_.max_range_m) return false;
  const double bearing = std::atan2(to.y(), to.x());
  if (std::abs(geometry::NormalizeAngle(bearing - pose.theta)) > 0.5 * options_.field_of_view_rad)
    return false;
  if (ApparentSizePx(options_.focal_px, l.size_m, range) < options_.min_size_px) return false;
  const double slack = options_.occlusion_tolerance_m + (IsSolid(l) ? 0.5 * l.size_m : 0.0);
  const double reach = std::max(0.0, range - slack);
  return laser_->CastRay(pose.Translation(), bearing, reach) >= reach;
}

std::vector<perception::LandmarkDetection> CameraSimulator::Detect(const geometry::Pose2& pose,
                                                                   Rng& rng) const {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    throw std::invalid_argument("CameraSimulator::Detect: non-finite pose");
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<perception::LandmarkDetection> out;
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    if (!IsVisible(pose, i)) continue;
    const world::WorldLandmark& l = landmarks_[i];
    const geometry::Vec2 local = pose.InverseTransform(l.pose.Translation());
    perception::LandmarkDetection d;
    d.landmark_id = l.id;
    d.bearing_rad = geometry::NormalizeAngle(std::atan2(local.y(), local.x()) +
                                             options_.bearing_noise_sigma_rad * gauss(rng));
    const double size = ApparentSizePx(options_.focal_px, l.size_m, local.norm());
    d.size_px = std::max(1e-3, size + options_.size_noise_sigma_px * gauss(rng));
    d.features = l.features;
    for (double& f : d.features) f += options_.feature_noise_sigma * gauss(rng);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace fleetmap::sim
