#include "central_planner/core/visibility_prediction.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "tests/unit/planner/selection/test_scenes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::EdgeKind;

TEST(VisibilityPredictionTest, EndPointsAreLabelChanges) {
  const auto data = testing::Corridor();
  const auto features = BoundaryFeatures(data.labelled, {});
  ASSERT_EQ(features.size(), 4u);  // every corner of the box joins a FULL and a FREE edge
  for (const BoundaryFeature& f : features) EXPECT_FALSE(f.is_corner);
}

TEST(VisibilityPredictionTest, CornersJoinFullEdgesAtARealAngle) {
  geometry::LabelledPolygon lp;
  // An L-shaped room, all walls seen, plus a nearly collinear vertex at (2, 0.001).
  lp.outer.vertices = {{0, 0}, {2, 0.001}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  lp.outer.kinds.assign(lp.outer.vertices.size(), EdgeKind::kFull);
  const auto features = BoundaryFeatures({lp}, {});
  EXPECT_EQ(features.size(), 6u);
  for (const BoundaryFeature& f : features) {
    EXPECT_TRUE(f.is_corner);
    EXPECT_GT((f.point - geometry::Vec2(2, 0.001)).norm(), 1e-6);
  }
}

TEST(VisibilityPredictionTest, LandmarksNeedRangeFieldOfViewAndLineOfSight) {
  auto data = testing::Corridor(20.0, 4.0);
  const geometry::Ring pillar{{10, 2.5}, {11, 2.5}, {11, 1.5}, {10, 1.5}};
  data.explored[0].holes = {pillar};
  const SegmentIndex boundary(BoundarySegments(data.explored));
  std::vector<messages::MapLandmark> landmarks(4);
  landmarks[0] = {1, "poster", 0.9, {9.0, 0.0}};   // on the wall, in front, in range
  landmarks[1] = {2, "poster", 0.8, {14.0, 2.0}};  // behind the pillar
  landmarks[2] = {3, "door", 0.7, {1.0, 4.0}};     // behind the robot
  landmarks[3] = {4, "door", 0.6, {19.0, 4.0}};    // out of range
  SensorModel sensor;
  sensor.max_range_m = 8.0;
  sensor.fov_rad = std::numbers::pi;
  const geometry::Pose2 pose{8.0, 2.0, 0.0};
  const auto seen = PredictPerception(pose, landmarks, {}, boundary, sensor);
  ASSERT_EQ(seen.p.size(), 1u);
  EXPECT_EQ(seen.landmark_ids[0], 1u);
  EXPECT_DOUBLE_EQ(seen.p[0], 0.9);
  sensor.fov_rad = 2.0 * std::numbers::pi;  // now the door behind counts too
  const auto all_round = PredictPerception(pose, landmarks, {}, boundary, sensor);
  EXPECT_EQ(all_round.p.size(), 2u);
}

TEST(VisibilityPredictionTest, CountsVisibleFeatures) {
  const auto data = testing::Corridor(10.0, 4.0);
  const SegmentIndex boundary(BoundarySegments(data.explored));
  const auto features = BoundaryFeatures(data.labelled, {});
  SensorModel sensor;
  sensor.max_range_m = 4.0;
  const auto seen = PredictPerception({9.0, 2.0, 0.0}, {}, features, boundary, sensor);
  EXPECT_EQ(seen.end_points, 2u);  // (10, 0) and (10, 4); the left end is out of range
  EXPECT_EQ(seen.corners, 0u);
  EXPECT_EQ(seen.NE(), 2u);
}

TEST(VisibilityPredictionTest, BadInputThrows) {
  const auto data = testing::Corridor();
  const SegmentIndex boundary(BoundarySegments(data.explored));
  std::vector<messages::MapLandmark> bad(1);
  bad[0].probability = 2.0;
  EXPECT_THROW(PredictPerception({1, 1, 0}, bad, {}, boundary, {}), std::invalid_argument);
  VisibilityPredictionOptions options;
  options.landmark_tolerance_m = -1.0;
  EXPECT_THROW(BoundaryFeatures(data.labelled, options), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
