#include "central_planner/core/utility.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "central_planner/core/option_checks.hpp"

namespace fleetmap::planner {
namespace {

constexpr const char* kOwner = "utility";

void CheckTerms(const UtilityTerms& terms) {
  RequireNonNegative(kOwner, terms.s, "s");
  RequireNonNegative(kOwner, terms.s_v, "s_v");
  RequireNonNegative(kOwner, terms.l_v, "l_v");
  RequireNonNegative(kOwner, terms.gamma, "gamma");
  RequireNonNegative(kOwner, terms.d_l, "d_l");
  if (!std::isfinite(terms.theta)) {
    throw std::invalid_argument("utility: theta must be finite");
  }
  for (double p : terms.p) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument("utility: every p_j must be in [0, 1], got " + std::to_string(p));
    }
  }
}

// log(a + e^b) for a >= 0 without forming e^b: log-sum-exp of log(a) and b.
double LogPlusExp(double a, double b) {
  if (a <= 0.0) return b;
  const double log_a = std::log(a);
  const double hi = std::max(log_a, b);
  const double lo = std::min(log_a, b);
  return hi + std::log1p(std::exp(lo - hi));
}

}  // namespace

void Validate(const UtilityOptions& options) {
  RequireNonNegative(kOwner, options.scale_l_v, "scale_l_v");
  RequireNonNegative(kOwner, options.scale_s, "scale_s");
  RequireNonNegative(kOwner, options.scale_s_v, "scale_s_v");
  RequireNonNegative(kOwner, options.scale_theta, "scale_theta");
  RequireNonNegative(kOwner, options.scale_gamma, "scale_gamma");
  RequireNonNegative(kOwner, options.scale_sqrt_s, "scale_sqrt_s");
  RequireNonNegative(kOwner, options.scale_landmarks, "scale_landmarks");
  RequireNonNegative(kOwner, options.scale_n_e, "scale_n_e");
  RequireNonNegative(kOwner, options.f_min_threshold_m, "f_min_threshold_m");
  if (!(options.f_min_low > 0.0 && options.f_min_low <= 1.0)) {
    throw std::invalid_argument("utility: f_min_low must be in (0, 1], got " +
                                std::to_string(options.f_min_low));
  }
}

double FMin(double d_l, const UtilityOptions& options) {
  return d_l < options.f_min_threshold_m ? options.f_min_low : 1.0;
}

UtilityBreakdown EvaluateUtility(const UtilityTerms& terms, const UtilityOptions& options) {
  Validate(options);
  CheckTerms(terms);
  UtilityBreakdown out;
  out.exploration =
      options.scale_l_v * terms.l_v - options.scale_s * terms.s - options.scale_s_v * terms.s_v;
  out.rotation = -options.scale_theta * std::abs(terms.theta);
  out.uncertainty = -std::log(options.scale_gamma * terms.gamma +
                              options.scale_sqrt_s * std::sqrt(terms.s) + 1.0);
  double mean_p = 0.0;  // n = 0: the mean is taken as 0
  if (!terms.p.empty()) {
    for (double p : terms.p) mean_p += p;
    mean_p /= static_cast<double>(terms.p.size());
  }
  out.perception = LogPlusExp(options.scale_landmarks * mean_p,
                              options.scale_n_e * static_cast<double>(terms.n_e));
  out.wall = std::log(FMin(terms.d_l, options));
  return out;
}

double LogUtility(const UtilityTerms& terms, const UtilityOptions& options) {
  return EvaluateUtility(terms, options).Total();
}

double LogUtilityStep1(const UtilityTerms& terms, const UtilityOptions& options) {
  UtilityBreakdown b = EvaluateUtility(terms, options);
  b.perception = 0.0;
  return b.Total();
}

double PathRotation(const geometry::Pose2& start, const std::vector<geometry::Vec2>& waypoints,
                    std::optional<double> goal_heading) {
  constexpr double kMinSegmentM = 1e-3;
  double heading = start.theta;
  double turn = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const geometry::Vec2 d = waypoints[i] - waypoints[i - 1];
    if (d.norm() < kMinSegmentM) continue;
    const double dir = std::atan2(d.y(), d.x());
    turn += std::abs(geometry::NormalizeAngle(dir - heading));
    heading = dir;
  }
  if (goal_heading) turn += std::abs(geometry::NormalizeAngle(*goal_heading - heading));
  return turn;
}

}  // namespace fleetmap::planner
