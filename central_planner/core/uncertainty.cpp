#include "central_planner/core/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "central_planner/core/option_checks.hpp"

namespace fleetmap::planner {
namespace {

constexpr const char* kOwner = "uncertainty";

}  // namespace

void Validate(const UncertaintyOptions& options) {
  RequireNonNegative(kOwner, options.distance_coefficient, "distance_coefficient");
  RequireNonNegative(kOwner, options.rotation_coefficient, "rotation_coefficient");
  RequireFraction(kOwner, options.scan_match_factor, "scan_match_factor");
  RequireFraction(kOwner, options.landmark_factor, "landmark_factor");
  RequireNonNegative(kOwner, options.minimum, "minimum");
}

UncertaintyModel::UncertaintyModel(UncertaintyOptions options, double initial_gamma)
    : options_(options) {
  Validate(options_);
  RequireNonNegative(kOwner, initial_gamma, "initial_gamma");
  base_ = std::max(initial_gamma, options_.minimum);
}

void UncertaintyModel::Move(double distance_m, double rotation_rad) {
  RequireNonNegative(kOwner, distance_m, "distance_m");
  if (!std::isfinite(rotation_rad)) {
    throw std::invalid_argument("uncertainty: rotation_rad must be finite");
  }
  distance_ += distance_m;
  rotation_ += std::abs(rotation_rad);
}

double UncertaintyModel::Gamma() const {
  return base_ + options_.distance_coefficient * std::sqrt(distance_) +
         options_.rotation_coefficient * rotation_;
}

double UncertaintyModel::Predict(double distance_m, double rotation_rad) const {
  UncertaintyModel copy = *this;
  copy.Move(distance_m, rotation_rad);
  return copy.Gamma();
}

void UncertaintyModel::Relocalise(double factor) {
  base_ = std::max(factor * Gamma(), options_.minimum);
  distance_ = 0.0;
  rotation_ = 0.0;
  ++fixes_;
}

void UncertaintyModel::OnScanMatchAccepted() {
  Relocalise(options_.scan_match_factor);
}

void UncertaintyModel::OnLandmarkRecognised() {
  Relocalise(options_.landmark_factor);
}

}  // namespace fleetmap::planner
