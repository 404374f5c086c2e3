#include "shared/sim/odometry_simulator.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace fleetmap::sim {
namespace {

// Below this translation the heading of the motion is undefined: a pure rotation.
constexpr double kMinTranslation = 1e-9;

void RequireFinitePose(const geometry::Pose2& p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
    throw std::invalid_argument(std::string(what) + ": non-finite pose");
}

// Always draws one number, so the stream does not depend on which variances are zero.
double Draw(double variance, Rng& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double g = gauss(rng);
  return variance > 0.0 ? g * std::sqrt(variance) : 0.0;
}

}  // namespace

void Validate(const OdometryOptions& o) {
  for (const double a : {o.alpha1, o.alpha2, o.alpha3, o.alpha4})
    if (!(std::isfinite(a) && a >= 0.0))
      throw std::invalid_argument("OdometryOptions: every alpha must be >= 0 and finite");
}

geometry::Pose2 OdometryMotion::AsPose() const {
  return {trans * std::cos(rot1), trans * std::sin(rot1), geometry::NormalizeAngle(rot1 + rot2)};
}

OdometryMotion Decompose(const geometry::Pose2& from, const geometry::Pose2& to) {
  RequireFinitePose(from, "Decompose");
  RequireFinitePose(to, "Decompose");
  const double dx = to.x - from.x, dy = to.y - from.y;
  OdometryMotion m;
  m.trans = std::hypot(dx, dy);
  if (m.trans > kMinTranslation) {
    m.rot1 = geometry::NormalizeAngle(std::atan2(dy, dx) - from.theta);
    if (std::abs(m.rot1) > std::numbers::pi / 2) {  // reversing
      m.rot1 = geometry::NormalizeAngle(m.rot1 + std::numbers::pi);
      m.trans = -m.trans;
    }
  } else {
    m.trans = 0.0;
  }
  m.rot2 = geometry::NormalizeAngle(to.theta - from.theta - m.rot1);
  return m;
}

OdometryMotion SampleOdometry(const geometry::Pose2& from, const geometry::Pose2& to,
                              const OdometryOptions& o, Rng& rng) {
  const OdometryMotion m = Decompose(from, to);
  const double r1 = m.rot1 * m.rot1, r2 = m.rot2 * m.rot2, t = m.trans * m.trans;
  // Draw order is fixed (rot1, trans, rot2) so that a seed gives the same readings.
  OdometryMotion noisy;
  noisy.rot1 = m.rot1 - Draw(o.alpha1 * r1 + o.alpha2 * t, rng);
  noisy.trans = m.trans - Draw(o.alpha3 * t + o.alpha4 * (r1 + r2), rng);
  noisy.rot2 = m.rot2 - Draw(o.alpha1 * r2 + o.alpha2 * t, rng);
  return noisy;
}

OdometrySimulator::OdometrySimulator(OdometryOptions options, geometry::Pose2 initial_estimate)
    : options_(options), estimate_(initial_estimate) {
  Validate(options_);
  RequireFinitePose(initial_estimate, "OdometrySimulator");
}

OdometryReading OdometrySimulator::Move(const geometry::Pose2& true_from,
                                        const geometry::Pose2& true_to, Rng& rng) {
  OdometryReading reading;
  reading.motion = SampleOdometry(true_from, true_to, options_, rng);
  reading.increment = reading.motion.AsPose();
  estimate_ = estimate_.Compose(reading.increment);
  distance_m_ += std::abs(reading.motion.trans);
  reading.estimate = estimate_;
  return reading;
}

}  // namespace fleetmap::sim
