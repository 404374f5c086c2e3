#pragma once
// The utility function T of the paper's equation 1 (section 3, after Tovar, Murrieta-Cid and
// Esteves, SIRS 2001):
//   T = e^(l_v - s - s_v) * e^(-|theta|) / (Gamma + sqrt(s) + 1)
//       * ((1/n) sum_j p_j + e^(N_e)) * f_min(d_l),
// evaluated in the log domain because e^(N_e) overflows a double for N_e > 709. Every term has
// a scale whose default (1) is the paper's; f_min is the step of the paper's figure 1.
#include <cstdint>
#include <optional>
#include <vector>

#include "shared/geometry/pose.hpp"

namespace fleetmap::planner {

// The terms of equation 1 for one candidate position, named as in the paper's table.
struct UtilityTerms {
  double s = 0.0;      // admissible path length from the robot (not the straight line), m
  double s_v = 0.0;    // distance from the candidate to the closest free edge, m
  double l_v = 0.0;    // length of that closest free edge, m
  double theta = 0.0;  // rotation needed to reach the candidate's configuration, rad
  double gamma = 0.0;  // the robot's cumulative uncertainty Gamma (uncertainty.hpp)
  // Identification probabilities p_j of the n landmarks in the candidate's visibility region.
  std::vector<double> p;
  std::uint32_t n_e = 0;  // corners and end points inside the visibility region
  double d_l = 1e9;       // minimum distance to a full edge, m
};

// Scales of the terms (the paper's equation has all of them 1) and the step f_min: f_min(d) =
// f_min_low for d < f_min_threshold_m (the paper's t), 1 from t on (figure 1).
struct UtilityOptions {
  double scale_l_v = 1.0;
  double scale_s = 1.0;
  double scale_s_v = 1.0;
  double scale_theta = 1.0;
  double scale_gamma = 1.0;
  double scale_sqrt_s = 1.0;
  double scale_landmarks = 1.0;  // multiplies (1/n) sum p_j
  double scale_n_e = 1.0;        // multiplies N_e in the exponent
  double f_min_threshold_m = 0.8;
  double f_min_low = 0.1;  // in (0, 1]
};

// Throws std::invalid_argument naming the field when an option is negative, non-finite, or
// f_min_low is outside (0, 1].
void Validate(const UtilityOptions& options);

// log T split into the paper's factors, for reports and tests.
struct UtilityBreakdown {
  double exploration = 0.0;  // scale_l_v l_v - scale_s s - scale_s_v s_v
  double rotation = 0.0;     // -scale_theta |theta|
  double uncertainty = 0.0;  // -log(scale_gamma Gamma + scale_sqrt_s sqrt(s) + 1)
  double perception = 0.0;   // log(scale_landmarks mean(p) + e^(scale_n_e N_e))
  double wall = 0.0;         // log f_min(d_l)
  double Total() const { return exploration + rotation + uncertainty + perception + wall; }
};

// f_min of the paper's figure 1.
double FMin(double d_l, const UtilityOptions& options);

// Every factor of log T. With n = 0 landmarks the mean is taken as 0, so the perception
// factor is scale_n_e N_e exactly; the sum with the landmarks is a stable log-sum-exp.
// Throws std::invalid_argument on a negative or non-finite s, s_v, l_v, gamma, d_l, a
// non-finite theta, or a p_j outside [0, 1].
UtilityBreakdown EvaluateUtility(const UtilityTerms& terms, const UtilityOptions& options = {});

// log T of equation 1 (EvaluateUtility(...).Total()).
double LogUtility(const UtilityTerms& terms, const UtilityOptions& options = {});

// Step 1 of the paper's two-step evaluation: only the terms known from where the robot stands
// (exploration, rotation, uncertainty, f_min). The perceptual factor is left out, i.e. taken
// as its value with no landmark and no corner (log(0 + e^0) = 0), so that step-1 and step-2
// values compare on one scale.
double LogUtilityStep1(const UtilityTerms& terms, const UtilityOptions& options = {});

// The rotation a differential-drive robot makes from `start` along the polyline `waypoints`
// (waypoints[0] is the start position): the sum of the absolute turns onto every segment
// longer than 1 mm, plus the final turn onto `goal_heading` when one is given. Used for theta.
double PathRotation(const geometry::Pose2& start, const std::vector<geometry::Vec2>& waypoints,
                    std::optional<double> goal_heading);

}  // namespace fleetmap::planner
