// ScanMatcher::Match with the guess as a Gaussian prior (MAP matching): in a corridor the
// axis the walls do not constrain stays at the guess while the offset across it and the
// heading are corrected; a refined pose beyond the prior's gate is never returned.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "shared/geometry/segment.hpp"
#include "shared/perception/laser_scan.hpp"
#include "shared/perception/scan_matcher.hpp"

namespace fleetmap::perception {
namespace {

using geometry::Pose2;
using geometry::Segment;
using geometry::Vec2;
using Points = std::vector<Vec2>;
constexpr double kDeg = std::numbers::pi / 180.0;

// End points (robot frame) of a noise-free 181-beam, 180-degree, 8 m scan from `pose`.
Points Scan(const std::vector<Segment>& walls, const Pose2& pose) {
  LaserScan scan;
  scan.angle_increment = kDeg;
  scan.ranges.assign(181, scan.range_max);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = pose.theta + scan.Angle(i);
    for (const Segment& w : walls)
      if (auto t = geometry::RayHit(pose.Translation(), {std::cos(a), std::sin(a)}, w))
        scan.ranges[i] = std::min(scan.ranges[i], *t);
  }
  return scan.ReturnPoints();
}

// Dense points along the walls (world frame), as the agent's map model holds them.
Points Dense(const std::vector<Segment>& walls, double step) {
  Points out;
  for (const Segment& w : walls)
    for (double t = 0.0; t <= w.Length(); t += step)
      out.push_back(w.a + t / w.Length() * (w.b - w.a));
  return out;
}

Eigen::Matrix3d Diagonal(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

TEST(ScanMatcherPriorTest, CorridorAxisIsKnownFromThePriorOnly) {
  // A 2 m wide corridor, 60 m long: nothing within the laser's reach fixes x.
  const std::vector<Segment> walls{{{-30, 0}, {30, 0}}, {{-30, 2}, {30, 2}}};
  const Pose2 truth{0.4, 1.06, 2.0 * kDeg};
  const Pose2 guess{0.55, 0.98, -1.0 * kDeg};  // 15 cm ahead, 8 cm and 3 degrees off
  const Points scan = Scan(walls, truth);
  const Points model = Dense(walls, 0.05);
  const MatchResult held = ScanMatcher().Match(scan, model, guess, Diagonal(0.1, 0.05));
  ASSERT_EQ(held.status, MatchStatus::kOk) << ToString(held.status);
  EXPECT_NEAR(held.pose.x, guess.x, 0.02);
  EXPECT_NEAR(held.pose.y, truth.y, 0.005);  // corrected by the walls
  EXPECT_NEAR(held.pose.theta, truth.theta, 0.1 * kDeg);
  // Along the corridor only the prior informs the pose: far less certain than across it.
  EXPECT_GT(held.covariance(0, 0), 100.0 * held.covariance(1, 1));
}

TEST(ScanMatcherPriorTest, AWrongJambCannotDragThePoseAlongTheCorridor) {
  // The corridor's only feature, a door jamb, is 25 cm further along in the model (an earlier,
  // wrong placement) than in the world.
  const std::vector<Segment> corridor{{{-30, 0}, {30, 0}}, {{-30, 2}, {30, 2}}};
  std::vector<Segment> walls = corridor, mapped = corridor;
  walls.push_back({{1.5, 0.0}, {1.5, 0.5}});
  mapped.push_back({{1.75, 0.0}, {1.75, 0.5}});
  const Pose2 truth{0.0, 1.06, 2.0 * kDeg};
  const Pose2 guess{0.0, 0.98, -1.0 * kDeg};  // right along the corridor
  const Points scan = Scan(walls, truth);
  const Points model = Dense(mapped, 0.05);
  const MatchResult free = ScanMatcher().Match(scan, model, guess);
  EXPECT_NEAR(free.pose.x, guess.x + 0.25, 0.03);  // dragged by the jamb
  // A 3 cm prior along the corridor: 25 cm lies beyond its gate.
  const MatchResult held = ScanMatcher().Match(scan, model, guess, Diagonal(0.03, 0.05));
  if (held.ok()) {
    EXPECT_NEAR(held.pose.x, guess.x, 4 * 0.03);
  }
  EXPECT_LT(std::abs(held.pose.x - guess.x), 0.15);
}

TEST(ScanMatcherPriorTest, NoPoseBeyondThePriorsGateIsReturned) {
  // A room with a pillar, so the true pose is the only good alignment.
  std::vector<Segment> walls{{{0, 0}, {8, 0}},       {{8, 0}, {8, 6}},   {{8, 6}, {0, 6}},
                             {{0, 6}, {0, 0}},       {{5, 2}, {5.5, 2}}, {{5.5, 2}, {5.5, 2.5}},
                             {{5.5, 2.5}, {5, 2.5}}, {{5, 2.5}, {5, 2}}};
  const Pose2 truth{3.0, 2.5, 0.2};
  const Pose2 guess{3.2, 2.4, 0.2 + 2.0 * kDeg};  // 22 cm and 2 degrees off
  const Points scan = Scan(walls, truth);
  const Points model = Dense(walls, 0.05);
  const ScanMatcher matcher;
  // A prior that admits the truth: found.
  const MatchResult loose = matcher.Match(scan, model, guess, Diagonal(0.15, 0.05));
  ASSERT_EQ(loose.status, MatchStatus::kOk) << ToString(loose.status);
  EXPECT_LT(std::hypot(loose.pose.x - truth.x, loose.pose.y - truth.y), 0.01);
  // A prior of 2 cm puts the truth 11 deviations away, beyond the default gate of 4: the
  // result is either refused or a pose within the gate, never the far alignment.
  const MatchResult tight = matcher.Match(scan, model, guess, Diagonal(0.02, 0.01));
  if (tight.ok()) {
    EXPECT_LT(std::hypot(tight.pose.x - guess.x, tight.pose.y - guess.y),
              4 * 0.02 * std::sqrt(2.0));
  }
  EXPECT_GT(std::hypot(tight.pose.x - truth.x, tight.pose.y - truth.y), 0.1);
  // Without a gate the tight prior only weighs: the walls still win.
  ScanMatcherOptions no_gate;
  no_gate.prior_gate_sigmas = 0.0;
  const MatchResult ungated = ScanMatcher(no_gate).Match(scan, model, guess, Diagonal(0.02, 0.01));
  EXPECT_LT(std::hypot(ungated.pose.x - truth.x, ungated.pose.y - truth.y),
            std::hypot(tight.pose.x - truth.x, tight.pose.y - truth.y));
}

// The end points (robot frame, or world frame when `world`) of a 181-beam, 180-degree, 8 m
// scan from `pose` with 1 cm Gaussian range noise.
Points NoisyScan(const std::vector<Segment>& walls, const Pose2& pose, std::mt19937& rng,
                 bool world) {
  std::normal_distribution<double> noise(0.0, 0.01);
  Points out;
  for (const Vec2& p : Scan(walls, pose)) {
    const Vec2 q = p * ((p.norm() + noise(rng)) / p.norm());
    out.push_back(world ? pose.Transform(q) : q);
  }
  return out;
}

TEST(ScanMatcherPriorTest, ALoneWallLeavesThePositionAlongItToThePrior) {
  // A robot 1.9 m from a long wall sees nothing else, as on KTH 50057024 (docs/benchmark.md,
  // problem 1). The model holds three earlier noisy scans of the wall. Along the wall only
  // the prior (10 cm, as after a refused scan used to leave it) informs the pose.
  const std::vector<Segment> walls{{{-1.9, -20.0}, {-1.9, 20.0}}};
  const Pose2 truth{0.0, 0.0, std::numbers::pi - 0.3};
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.01, 0.01, 0.0104).asDiagonal();
  const auto mean_slide = [&](const ScanMatcherOptions& options) {
    double sum = 0.0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::mt19937 rng(seed);
      Points model;
      for (double y : {-0.6, -0.3, 0.0}) {
        const Points m = NoisyScan(walls, {0.0, y, std::numbers::pi}, rng, true);
        model.insert(model.end(), m.begin(), m.end());
      }
      const MatchResult r =
          ScanMatcher(options).Match(NoisyScan(walls, truth, rng, false), model, truth, prior);
      sum += std::abs(r.pose.y - truth.y);
    }
    return sum / 20.0;
  };
  ScanMatcherOptions options;
  options.search_window_m = 0.3;
  options.search_window_rad = 0.3;
  // Measured 4.4 cm over 40 seeds of this scene with the default 5 cm point sigma.
  EXPECT_LT(mean_slide(options), 0.08);
  // With a 2 cm point sigma the prior counts like one of the ~100 returns and the noise of
  // scan and model drags the pose along the wall: measured 21 cm.
  options.prior_residual_sigma_m = 0.02;
  EXPECT_GT(mean_slide(options), 0.12) << "the test's scene must show the slide";
}

TEST(ScanMatcherPriorTest, NotPositiveDefiniteCovarianceMeansNoPrior) {
  const std::vector<Segment> walls{{{-30, 0}, {30, 0}}, {{-30, 2}, {30, 2}}, {{3, 0}, {3, 2}}};
  const Pose2 truth{0.4, 1.0, 0.0};
  const Pose2 guess{0.5, 1.05, 0.02};
  const Points scan = Scan(walls, truth);
  const Points model = Dense(walls, 0.05);
  const ScanMatcher matcher;
  const MatchResult plain = matcher.Match(scan, model, guess);
  const MatchResult zero = matcher.Match(scan, model, guess, Eigen::Matrix3d::Zero());
  ASSERT_EQ(plain.status, MatchStatus::kOk);
  EXPECT_DOUBLE_EQ(zero.pose.x, plain.pose.x);
  EXPECT_DOUBLE_EQ(zero.pose.theta, plain.pose.theta);
  ScanMatcherOptions bad;
  bad.prior_residual_sigma_m = 0.0;
  EXPECT_THROW(ScanMatcher{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::perception
