#include "central_planner/core/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fleetmap::planner {
namespace {

void RequireNonNegative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("uncertainty: ") + name +
                                " must be finite and >= 0, got " + std::to_string(value));
  }
}

void RequireFactor(double value, const char* name) {
  if (!(value >= 0.0 && value <= 1.0)) {
    throw std::invalid_argument(std::string("uncertainty: ") + name + " must be in [0, 1], got " +
                                std::to_string(value));
  }
}

}  // namespace

void Validate(const UncertaintyOptions& options) {
  RequireNonNegative(options.distance_coefficient, "distance_coefficient");
  RequireNonNegative(options.rotation_coefficient, "rotation_coefficient");
  RequireFactor(options.scan_match_factor, "scan_match_factor");
  RequireFactor(options.landmark_factor, "landmark_factor");
  RequireNonNegative(options.minimum, "minimum");
}

UncertaintyModel::UncertaintyModel(UncertaintyOptions options, double initial_gamma)
    : options_(options) {
  Validate(options_);
  RequireNonNegative(initial_gamma, "initial_gamma");
  base_ = std::max(initial_gamma, options_.minimum);
}

void UncertaintyModel::Move(double distance_m, double rotation_rad) {
  RequireNonNegative(distance_m, "distance_m");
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
