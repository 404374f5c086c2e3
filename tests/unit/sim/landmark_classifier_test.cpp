#include "shared/perception/landmark_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>

namespace fleetmap::perception {
namespace {

LandmarkClass Class(const std::string& name, Eigen::Vector3d mean, double sigma, double prior = 1.0,
                    double size = 0.6) {
  return {name, size, mean, Eigen::Matrix3d::Identity() * sigma * sigma, prior};
}

std::vector<LandmarkClass> Database() {
  return {Class("poster", {1.4, 0.7, 0.6}, 0.1), Class("door", {2.3, 0.45, 0.2}, 0.1, 1.0, 0.9),
          Class("column", {8.0, 0.5, 0.1}, 0.3, 1.0, 0.3)};
}

TEST(LandmarkClassifierTest, AWellSeparatedClassIsRecognised) {
  const LandmarkClassifier c(Database());
  const Classification r = c.Classify(std::vector<double>{2.25, 0.47, 0.22});
  EXPECT_EQ(r.status, ClassifyStatus::kLandmark);
  EXPECT_EQ(r.best_class, 1u);
  EXPECT_GT(r.probability, 0.99);
  ASSERT_EQ(r.posteriors.size(), 3u);
  EXPECT_NEAR(r.posteriors[0] + r.posteriors[1] + r.posteriors[2], 1.0, 1e-12);
}

TEST(LandmarkClassifierTest, AnAmbiguousFeatureIsOnlyAnObstacle) {
  const LandmarkClassifier c({Class("a", {0, 0, 0}, 1.0), Class("b", {1, 0, 0}, 1.0)});
  const Classification r = c.Classify(std::vector<double>{0.5, 0.3, -0.2});
  EXPECT_NEAR(r.probability, 0.5, 1e-12);  // equidistant from equal Gaussians
  EXPECT_EQ(r.status, ClassifyStatus::kObstacle);
}

TEST(LandmarkClassifierTest, PriorsMatter) {
  // At the midpoint the likelihoods are equal, so the posterior is the normalised prior.
  const LandmarkClassifier c({Class("a", {0, 0, 0}, 1.0, 9.0), Class("b", {1, 0, 0}, 1.0, 1.0)});
  const Classification r = c.Classify(std::vector<double>{0.5, 0, 0});
  EXPECT_EQ(r.best_class, 0u);
  EXPECT_NEAR(r.probability, 0.9, 1e-12);
  EXPECT_EQ(r.status, ClassifyStatus::kLandmark);
  const LandmarkClassifier strict({Class("a", {0, 0, 0}, 1.0, 9.0), Class("b", {1, 0, 0}, 1.0)},
                                  {.threshold = 0.95});
  EXPECT_EQ(strict.Classify(std::vector<double>{0.5, 0, 0}).status, ClassifyStatus::kObstacle);
}

TEST(LandmarkClassifierTest, MatchesDirectBayesRuleWithAFullCovariance) {
  Eigen::Matrix2d cov;
  cov << 1.0, 0.8, 0.8, 1.0;
  const LandmarkClass a{"a", 1.0, Eigen::Vector2d(0, 0), cov, 0.3};
  const LandmarkClass b{"b", 1.0, Eigen::Vector2d(1, -1), Eigen::Matrix2d::Identity() * 0.5, 0.7};
  const LandmarkClassifier c({a, b});
  const Eigen::Vector2d x(0.7, 0.2);
  auto pdf = [&](const LandmarkClass& k) {
    const Eigen::Vector2d d = x - k.mean;
    const Eigen::Matrix2d s = k.covariance;
    return std::exp(-0.5 * d.dot(s.inverse() * d)) / (2 * std::numbers::pi * std::sqrt(s.determinant()));
  };
  const double pa = 0.3 * pdf(a), pb = 0.7 * pdf(b);
  const Classification r = c.Classify(Eigen::VectorXd(x));
  EXPECT_NEAR(r.posteriors[0], pa / (pa + pb), 1e-12);
  EXPECT_NEAR(r.posteriors[1], pb / (pa + pb), 1e-12);
}

TEST(LandmarkClassifierTest, FarOutliersStayFiniteAndTheGateRejectsThem) {
  const LandmarkClassifier c(Database());
  const Classification r = c.Classify(std::vector<double>{500.0, -300.0, 1e3});
  for (double p : r.posteriors) EXPECT_TRUE(std::isfinite(p));
  EXPECT_NEAR(r.posteriors[0] + r.posteriors[1] + r.posteriors[2], 1.0, 1e-12);
  const LandmarkClassifier gated(Database(), {.threshold = 0.8, .max_mahalanobis = 5.0});
  EXPECT_EQ(gated.Classify(std::vector<double>{500.0, -300.0, 1e3}).status,
            ClassifyStatus::kOutOfDatabase);
  EXPECT_EQ(gated.Classify(std::vector<double>{1.4, 0.7, 0.6}).status, ClassifyStatus::kLandmark);
}

TEST(LandmarkClassifierTest, BadFeaturesGiveBadInputNotACrash) {
  const LandmarkClassifier c(Database());
  EXPECT_EQ(c.Classify(std::vector<double>{1.0, 2.0}).status, ClassifyStatus::kBadInput);
  EXPECT_EQ(c.Classify(std::vector<double>{}).status, ClassifyStatus::kBadInput);
  EXPECT_EQ(c.Classify(std::vector<double>{1.0, NAN, 0.0}).status, ClassifyStatus::kBadInput);
  EXPECT_TRUE(c.Classify(std::vector<double>{1.0, 2.0}).posteriors.empty());
  EXPECT_STREQ(ToString(ClassifyStatus::kBadInput), "bad_input");
}

TEST(LandmarkClassifierTest, BadDatabasesThrow) {
  EXPECT_THROW(LandmarkClassifier({}), std::invalid_argument);
  auto db = Database();
  db[1].covariance(0, 0) = -1.0;
  EXPECT_THROW(LandmarkClassifier{db}, std::invalid_argument);
  db = Database();
  db[2].mean = Eigen::Vector2d(1, 2);
  EXPECT_THROW(LandmarkClassifier{db}, std::invalid_argument);
  db = Database();
  db[2].name = "poster";
  EXPECT_THROW(LandmarkClassifier{db}, std::invalid_argument);
  db = Database();
  db[0].prior = 0.0;
  EXPECT_THROW(LandmarkClassifier{db}, std::invalid_argument);
  EXPECT_THROW(LandmarkClassifier(Database(), {.threshold = 1.5}), std::invalid_argument);
  LandmarkClass asym = Class("x", {0, 0, 0}, 1.0);
  asym.covariance(0, 1) = 0.5;
  ASSERT_TRUE(CheckLandmarkClass(asym).has_value());
  EXPECT_EQ(CheckLandmarkClass(asym)->field, "covariance");
}

TEST(LandmarkClassifierTest, ObservationRangeFromKnownSizeAndWorldPosition) {
  const LandmarkClassifier c(Database());
  const LandmarkDetection d{7, std::numbers::pi / 2, 500.0 * 0.9 / 3.0, {2.3, 0.45, 0.2}};
  const geometry::Pose2 robot{1.0, 2.0, std::numbers::pi / 2};
  const ObservationResult r = MakeObservation(c, d, robot, 500.0);
  ASSERT_TRUE(r.observation.has_value());
  EXPECT_EQ(r.observation->class_name, "door");
  EXPECT_EQ(r.observation->landmark_id, 7u);
  EXPECT_NEAR(r.observation->range_m, 3.0, 1e-12);
  EXPECT_NEAR(r.observation->position.x(), -2.0, 1e-12);  // 3 m to the robot's left (west)
  EXPECT_NEAR(r.observation->position.y(), 2.0, 1e-12);
  EXPECT_NEAR(r.observation->probability, r.classification.probability, 0.0);
}

TEST(LandmarkClassifierTest, ObservationOfBadOrAmbiguousDetectionsIsEmpty) {
  const LandmarkClassifier c(Database());
  const geometry::Pose2 robot{0, 0, 0};
  LandmarkDetection d{1, 0.0, 0.0, {1.4, 0.7, 0.6}};
  EXPECT_EQ(MakeObservation(c, d, robot, 500.0).classification.status, ClassifyStatus::kBadInput);
  d.size_px = 50.0;
  d.features = {1.85, 0.575, 0.4};  // midway between poster and door
  const ObservationResult r = MakeObservation(c, d, robot, 500.0);
  EXPECT_EQ(r.classification.status, ClassifyStatus::kObstacle);
  EXPECT_FALSE(r.observation.has_value());
  EXPECT_THROW(MakeObservation(c, d, robot, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::perception
