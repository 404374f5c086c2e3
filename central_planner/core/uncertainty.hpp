#pragma once
// The paper's "very simple model of the uncertainty" (section 3, two-step evaluation): the
// cumulative uncertainty Gamma of equation 1 grows proportional to the square root of the
// distance travelled, plus a term for the rotation made ("it is preferred that the robot
// travels straight than rotating"), and drops when the robot re-localises: a scan match
// accepted against the map (section 3.3) reduces it, a landmark recognised (section 3.1)
// reduces it more.
//
// Gamma = base + k_d sqrt(D) + k_r R, where D and R are the distance and the absolute rotation
// since the last re-localisation, and base is what the last re-localisation left. So the
// growth follows the square root of the distance travelled, not of each move separately.
#include <cstdint>

namespace fleetmap::planner {

struct UncertaintyOptions {
  double distance_coefficient = 0.1;   // k_d, Gamma units per sqrt(m)
  double rotation_coefficient = 0.05;  // k_r, Gamma units per rad
  double scan_match_factor = 0.5;      // Gamma *= this on an accepted scan match, in [0, 1]
  double landmark_factor = 0.2;        // Gamma *= this on a recognised landmark, in [0, 1]
  double minimum = 0.0;                // Gamma never drops below this
};

// Throws std::invalid_argument naming the field when an option is out of range.
void Validate(const UncertaintyOptions& options);

// One robot's cumulative uncertainty Gamma (a scalar, in the units of equation 1).
class UncertaintyModel {
 public:
  // Throws std::invalid_argument on bad options or a negative/non-finite initial value.
  explicit UncertaintyModel(UncertaintyOptions options = {}, double initial_gamma = 0.0);

  // A motion of distance_m metres with rotation_rad (its absolute value counts).
  // Throws std::invalid_argument on a negative or non-finite distance or non-finite rotation.
  void Move(double distance_m, double rotation_rad);
  // Re-localisation by an accepted scan match (paper 3.3).
  void OnScanMatchAccepted();
  // Re-localisation on a recognised landmark (paper 3.1): a stronger reduction.
  void OnLandmarkRecognised();

  // Gamma now.
  double Gamma() const;
  // Gamma after a hypothetical further motion, without changing the model.
  double Predict(double distance_m, double rotation_rad) const;
  // Distance since the last re-localisation.
  double DistanceSinceFix() const { return distance_; }
  std::uint64_t Relocalisations() const { return fixes_; }
  const UncertaintyOptions& options() const { return options_; }

 private:
  void Relocalise(double factor);

  UncertaintyOptions options_;
  double base_ = 0.0;
  double distance_ = 0.0;
  double rotation_ = 0.0;
  std::uint64_t fixes_ = 0;
};

}  // namespace fleetmap::planner
