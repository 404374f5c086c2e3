#include "central_planner/core/utility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fleetmap::planner {
namespace {

// A typical candidate: 3 m away, 0.5 m from a 2 m free edge, far from walls.
UtilityTerms Base() {
  UtilityTerms t;
  t.s = 3.0;
  t.s_v = 0.5;
  t.l_v = 2.0;
  t.theta = 0.4;
  t.gamma = 0.2;
  t.p = {0.7};
  t.n_e = 2;
  t.d_l = 2.0;
  return t;
}

TEST(UtilityTest, MatchesEquationOneDirectly) {
  const UtilityTerms t = Base();
  const double direct = std::exp(t.l_v - t.s - t.s_v) * std::exp(-std::abs(t.theta)) /
                        (t.gamma + std::sqrt(t.s) + 1.0) * (0.7 + std::exp(2.0)) * 1.0;
  EXPECT_NEAR(LogUtility(t), std::log(direct), 1e-12);
}

TEST(UtilityTest, CloserIsBetter) {
  UtilityTerms near = Base();
  UtilityTerms far = Base();
  far.s = 6.0;
  EXPECT_GT(LogUtility(near), LogUtility(far));
  far = Base();
  far.s_v = 1.5;
  EXPECT_GT(LogUtility(near), LogUtility(far));
}

TEST(UtilityTest, LongerFreeEdgeIsBetter) {
  UtilityTerms longer = Base();
  longer.l_v = 5.0;
  EXPECT_GT(LogUtility(longer), LogUtility(Base()));
}

TEST(UtilityTest, MoreRotationIsWorseWhateverItsSign) {
  UtilityTerms turn = Base();
  turn.theta = 2.0;
  EXPECT_LT(LogUtility(turn), LogUtility(Base()));
  UtilityTerms negative = Base();
  negative.theta = -0.4;
  EXPECT_DOUBLE_EQ(LogUtility(negative), LogUtility(Base()));
}

TEST(UtilityTest, MoreUncertaintyIsWorse) {
  UtilityTerms unsure = Base();
  unsure.gamma = 3.0;
  EXPECT_LT(LogUtility(unsure), LogUtility(Base()));
}

TEST(UtilityTest, LandmarksAndCornersAreBetter) {
  UtilityTerms none = Base();
  none.p.clear();
  none.n_e = 0;
  UtilityTerms landmark = none;
  landmark.p = {0.9};
  EXPECT_GT(LogUtility(landmark), LogUtility(none));
  UtilityTerms surer = landmark;
  surer.p = {0.99};
  EXPECT_GT(LogUtility(surer), LogUtility(landmark));
  UtilityTerms corners = none;
  corners.n_e = 3;
  EXPECT_GT(LogUtility(corners), LogUtility(none));
  EXPECT_NEAR(LogUtility(corners) - LogUtility(none), 3.0, 1e-12);
}

TEST(UtilityTest, NearAWallFMinIsLow) {
  UtilityOptions options;
  UtilityTerms near_wall = Base();
  near_wall.d_l = options.f_min_threshold_m * 0.5;
  EXPECT_DOUBLE_EQ(FMin(near_wall.d_l, options), options.f_min_low);
  EXPECT_DOUBLE_EQ(FMin(options.f_min_threshold_m, options), 1.0);
  EXPECT_NEAR(LogUtility(Base()) - LogUtility(near_wall), -std::log(options.f_min_low), 1e-12);
}

TEST(UtilityTest, ManyCornersDoNotOverflow) {
  UtilityTerms t = Base();
  t.n_e = 800;  // e^800 is not a double
  const double log_t = LogUtility(t);
  ASSERT_TRUE(std::isfinite(log_t));
  UtilityTerms t0 = Base();
  t0.n_e = 0;
  t0.p.clear();
  // log(mean p + e^800) = 800 up to rounding.
  EXPECT_NEAR(log_t - LogUtility(t0), 800.0, 1e-9);
  t.n_e = 801;
  EXPECT_GT(LogUtility(t), log_t);
}

TEST(UtilityTest, NoLandmarkTakesTheMeanAsZero) {
  UtilityTerms t = Base();
  t.p.clear();
  t.n_e = 0;
  const UtilityBreakdown b = EvaluateUtility(t);
  EXPECT_DOUBLE_EQ(b.perception, 0.0);  // log(0 + e^0)
  EXPECT_TRUE(std::isfinite(b.Total()));
}

TEST(UtilityTest, Step1LeavesOutPerceptionOnly) {
  UtilityTerms t = Base();
  const UtilityBreakdown b = EvaluateUtility(t);
  EXPECT_NEAR(LogUtilityStep1(t), b.Total() - b.perception, 1e-12);
  UtilityTerms other = t;
  other.p = {0.1, 0.2};
  other.n_e = 9;
  EXPECT_DOUBLE_EQ(LogUtilityStep1(other), LogUtilityStep1(t));
}

TEST(UtilityTest, ScalesWeighTheirTerm) {
  UtilityOptions no_rotation;
  no_rotation.scale_theta = 0.0;
  UtilityTerms turn = Base();
  turn.theta = 3.0;
  EXPECT_DOUBLE_EQ(LogUtility(turn, no_rotation), LogUtility(Base(), no_rotation));
  UtilityOptions double_s;
  double_s.scale_s = 2.0;
  EXPECT_NEAR(LogUtility(Base()) - LogUtility(Base(), double_s), Base().s, 1e-12);
}

TEST(UtilityTest, BadInputThrows) {
  UtilityTerms t = Base();
  t.s = -1.0;
  EXPECT_THROW(LogUtility(t), std::invalid_argument);
  t = Base();
  t.s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(LogUtility(t), std::invalid_argument);
  t = Base();
  t.p = {1.5};
  EXPECT_THROW(LogUtility(t), std::invalid_argument);
  t = Base();
  t.theta = std::nan("");
  EXPECT_THROW(LogUtility(t), std::invalid_argument);
  UtilityOptions bad;
  bad.f_min_low = 0.0;
  EXPECT_THROW(LogUtility(Base(), bad), std::invalid_argument);
  bad = UtilityOptions{};
  bad.scale_s = -1.0;
  EXPECT_THROW(Validate(bad), std::invalid_argument);
}

TEST(PathRotationTest, SumsTurnsAlongThePath) {
  const geometry::Pose2 start{0, 0, 0};
  EXPECT_NEAR(PathRotation(start, {{0, 0}, {1, 0}}, std::nullopt), 0.0, 1e-12);
  EXPECT_NEAR(PathRotation(start, {{0, 0}, {0, 1}}, std::nullopt), std::numbers::pi / 2, 1e-12);
  // Left turn, right turn back, then a final right turn to face -y: three quarter turns.
  EXPECT_NEAR(PathRotation(start, {{0, 0}, {0, 1}, {1, 1}}, -std::numbers::pi / 2),
              1.5 * std::numbers::pi, 1e-12);
  // No motion: only the final turn counts.
  EXPECT_NEAR(PathRotation(start, {{0, 0}}, 1.0), 1.0, 1e-12);
}

}  // namespace
}  // namespace fleetmap::planner
