#include "central_planner/core/uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fleetmap::planner {
namespace {

TEST(UncertaintyTest, GrowsWithTheSquareRootOfTheDistance) {
  UncertaintyOptions options;
  options.rotation_coefficient = 0.0;
  UncertaintyModel model(options);
  EXPECT_DOUBLE_EQ(model.Gamma(), 0.0);
  model.Move(4.0, 0.0);
  EXPECT_NEAR(model.Gamma(), options.distance_coefficient * 2.0, 1e-12);
  model.Move(5.0, 0.0);  // 9 m since the last fix
  EXPECT_NEAR(model.Gamma(), options.distance_coefficient * 3.0, 1e-12);
  EXPECT_NEAR(model.DistanceSinceFix(), 9.0, 1e-12);
}

TEST(UncertaintyTest, RotationAddsWhateverItsSign) {
  UncertaintyModel straight;
  UncertaintyModel turning;
  straight.Move(2.0, 0.0);
  turning.Move(2.0, -1.0);
  EXPECT_GT(turning.Gamma(), straight.Gamma());
  EXPECT_NEAR(turning.Gamma() - straight.Gamma(), UncertaintyOptions{}.rotation_coefficient, 1e-12);
}

TEST(UncertaintyTest, RelocalisationReducesAndLandmarksReduceMore) {
  UncertaintyModel matched;
  UncertaintyModel landmark;
  matched.Move(16.0, 1.0);
  landmark.Move(16.0, 1.0);
  const double before = matched.Gamma();
  matched.OnScanMatchAccepted();
  landmark.OnLandmarkRecognised();
  EXPECT_LT(matched.Gamma(), before);
  EXPECT_LT(landmark.Gamma(), matched.Gamma());
  EXPECT_EQ(matched.Relocalisations(), 1u);
  EXPECT_DOUBLE_EQ(matched.DistanceSinceFix(), 0.0);
  // Growth restarts from what the fix left.
  const double after = matched.Gamma();
  matched.Move(1.0, 0.0);
  EXPECT_NEAR(matched.Gamma(), after + UncertaintyOptions{}.distance_coefficient, 1e-12);
}

TEST(UncertaintyTest, PredictDoesNotChangeTheModel) {
  UncertaintyModel model;
  model.Move(1.0, 0.5);
  const double now = model.Gamma();
  EXPECT_GT(model.Predict(3.0, 0.2), now);
  EXPECT_DOUBLE_EQ(model.Gamma(), now);
}

TEST(UncertaintyTest, MinimumIsKept) {
  UncertaintyOptions options;
  options.minimum = 0.05;
  UncertaintyModel model(options);
  model.OnLandmarkRecognised();
  EXPECT_DOUBLE_EQ(model.Gamma(), 0.05);
}

TEST(UncertaintyTest, BadInputThrows) {
  UncertaintyModel model;
  EXPECT_THROW(model.Move(-1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(model.Move(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(model.Move(1.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  UncertaintyOptions bad;
  bad.scan_match_factor = 1.5;
  EXPECT_THROW(UncertaintyModel{bad}, std::invalid_argument);
  EXPECT_THROW(UncertaintyModel({}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
