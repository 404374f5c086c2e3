#include "shared/sim/odometry_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fleetmap::sim {
namespace {

using geometry::Pose2;
constexpr double kPi = std::numbers::pi;

struct Moments {
  double mean = 0, var = 0;
};

Moments Of(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= double(v.size());
  for (double x : v) m.var += (x - m.mean) * (x - m.mean);
  m.var /= double(v.size() - 1);
  return m;
}

TEST(OdometrySimulatorTest, DecompositionRecoversTheRelativePose) {
  const Pose2 a{1.0, 2.0, 0.4}, b{3.0, 1.0, -2.0};
  const OdometryMotion m = Decompose(a, b);
  const Pose2 back = a.Compose(m.AsPose());
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(geometry::NormalizeAngle(back.theta - b.theta), 0.0, 1e-12);
}

TEST(OdometrySimulatorTest, ReversingGivesANegativeTranslation) {
  const OdometryMotion m = Decompose({0, 0, 0}, {-1.0, 0.1, 0.0});
  EXPECT_LT(m.trans, 0.0);
  EXPECT_LT(std::abs(m.rot1), 0.2);
  const OdometryMotion turn = Decompose({1, 1, 0.5}, {1, 1, 2.0});
  EXPECT_EQ(turn.trans, 0.0);
  EXPECT_EQ(turn.rot1, 0.0);
  EXPECT_NEAR(turn.rot2, 1.5, 1e-12);
}

TEST(OdometrySimulatorTest, ZeroNoiseIntegratesExactly) {
  OdometrySimulator odo({0, 0, 0, 0}, {0, 0, 0});
  Rng rng = MakeRng(1);
  const std::vector<Pose2> path{{0, 0, 0}, {2, 0, 0}, {2, 2, kPi / 2}, {0, 2, kPi}, {0, 0, -kPi / 2}, {0.5, -0.3, 1.0}};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const OdometryReading r = odo.Move(path[i - 1], path[i], rng);
    EXPECT_NEAR(r.estimate.x, path[i].x, 1e-12);
    EXPECT_NEAR(r.estimate.y, path[i].y, 1e-12);
    EXPECT_NEAR(geometry::NormalizeAngle(r.estimate.theta - path[i].theta), 0.0, 1e-12);
  }
  EXPECT_NEAR(odo.distance_m(), 2 + 2 + 2 + 2 + std::hypot(0.5, 0.3), 1e-12);
}

// Mean and variance of each noisy component match table 5.6 of Thrun et al. (2005).
TEST(OdometrySimulatorTest, NoiseStatisticsFollowTheMotionModel) {
  const OdometryOptions o{0.02, 0.01, 0.03, 0.015};
  const Pose2 a{0, 0, 0.1};
  const Pose2 b{std::cos(0.4) * 1.5, std::sin(0.4) * 1.5, -0.2};  // rot1 0.3, trans 1.5, rot2 -0.6
  const OdometryMotion truth = Decompose(a, b);
  Rng rng = MakeRng(42);
  const int n = 40000;
  std::vector<double> r1, t, r2;
  for (int i = 0; i < n; ++i) {
    const OdometryMotion m = SampleOdometry(a, b, o, rng);
    r1.push_back(m.rot1), t.push_back(m.trans), r2.push_back(m.rot2);
  }
  const double v_r1 = o.alpha1 * truth.rot1 * truth.rot1 + o.alpha2 * truth.trans * truth.trans;
  const double v_t = o.alpha3 * truth.trans * truth.trans +
                     o.alpha4 * (truth.rot1 * truth.rot1 + truth.rot2 * truth.rot2);
  const double v_r2 = o.alpha1 * truth.rot2 * truth.rot2 + o.alpha2 * truth.trans * truth.trans;
  const struct { Moments m; double mean, var; } cases[] = {
      {Of(r1), truth.rot1, v_r1}, {Of(t), truth.trans, v_t}, {Of(r2), truth.rot2, v_r2}};
  for (const auto& c : cases) {
    EXPECT_NEAR(c.m.mean, c.mean, 5 * std::sqrt(c.var / n));
    EXPECT_NEAR(c.m.var, c.var, 5 * c.var * std::sqrt(2.0 / n));
  }
}

TEST(OdometrySimulatorTest, DriftGrowsAndResetReplacesTheEstimate) {
  OdometrySimulator odo({}, {0, 0, 0});
  Rng rng = MakeRng(7);
  Pose2 truth{0, 0, 0};
  for (int i = 0; i < 200; ++i) {
    const Pose2 next = truth.Compose({0.5, 0.0, 0.1});
    odo.Move(truth, next, rng);
    truth = next;
  }
  EXPECT_GT(std::hypot(odo.estimate().x - truth.x, odo.estimate().y - truth.y), 0.01);
  odo.ResetEstimate(truth);
  EXPECT_EQ(odo.estimate().x, truth.x);
  EXPECT_NEAR(odo.distance_m(), 100.0, 10.0);
}

TEST(OdometrySimulatorTest, SameSeedSameReadings) {
  Rng a = MakeRng(3), b = MakeRng(3);
  const Pose2 p{0, 0, 0}, q{1, 0.5, 0.3};
  const OdometryMotion ma = SampleOdometry(p, q, {}, a), mb = SampleOdometry(p, q, {}, b);
  EXPECT_EQ(ma.rot1, mb.rot1);
  EXPECT_EQ(ma.trans, mb.trans);
  EXPECT_EQ(ma.rot2, mb.rot2);
}

TEST(OdometrySimulatorTest, BadInputThrows) {
  EXPECT_THROW(OdometrySimulator({-0.1, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(OdometrySimulator({0, NAN, 0, 0}), std::invalid_argument);
  OdometrySimulator odo;
  Rng rng = MakeRng(1);
  EXPECT_THROW(odo.Move({0, 0, 0}, {NAN, 0, 0}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::sim
