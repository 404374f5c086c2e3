#pragma once
// The `predicted` mode of step 2 of the paper's two-step evaluation (section 3): instead of
// driving to a candidate and perceiving (the `glimpse` mode), predict from the map what the
// robot would perceive there. The predicted visibility region is the part of the explored map
// within the sensor's range and field of view that the candidate sees: a point counts when
// the segment to it stays inside the explored map. Predicted are the known landmarks there
// (their identification probabilities p_j, paper 3.1) and the features "such as corners,
// that allow the matching between the areas already explored" (N_e): corners, vertices of the
// labelled boundary joining two FULL edges at a real angle, and end points, vertices where
// the label changes between FULL and FREE.
#include <cstdint>
#include <vector>

#include "central_planner/core/selection_index.hpp"
#include "central_planner/core/selection_scene.hpp"

namespace fleetmap::planner {

struct VisibilityPredictionOptions {
  // A corner's two full edges must turn by at least this angle (nearly collinear vertices
  // left by the union are not corners).
  double min_corner_angle_rad = 0.35;
  // Sight lines end this far before a corner or end point (they lie on the boundary) ...
  double feature_tolerance_m = 0.02;
  // ... and this far before a landmark (a column's centre lies inside the obstacle).
  double landmark_tolerance_m = 0.3;
};

// Throws std::invalid_argument naming the field when an option is negative or non-finite.
void Validate(const VisibilityPredictionOptions& options);

// What a robot at a pose is predicted to perceive.
struct PredictedPerception {
  std::vector<double> p;                    // p_j of the visible landmarks
  std::vector<std::uint32_t> landmark_ids;  // their ids, in the same order
  std::uint32_t corners = 0;
  std::uint32_t end_points = 0;
  std::uint32_t NE() const { return corners + end_points; }
};

// A feature point of the labelled boundary.
struct BoundaryFeature {
  geometry::Vec2 point{0.0, 0.0};
  bool is_corner = false;  // false: an end point (FULL/FREE label change)
};

// The corners and end points of the labelled boundary.
std::vector<BoundaryFeature> BoundaryFeatures(const std::vector<geometry::LabelledPolygon>& map,
                                              const VisibilityPredictionOptions& options);

// True when `point` lies within the sensor's range and field of view from `pose` and the
// segment from the pose to `point` pulled back by tolerance_m touches no boundary edge.
bool PredictVisible(const geometry::Pose2& pose, const geometry::Vec2& point,
                    const SegmentIndex& boundary, const SensorModel& sensor, double tolerance_m);

// Landmarks and features a robot at `pose` would perceive. `features` from BoundaryFeatures.
PredictedPerception PredictPerception(const geometry::Pose2& pose,
                                      const std::vector<messages::MapLandmark>& landmarks,
                                      const std::vector<BoundaryFeature>& features,
                                      const SegmentIndex& boundary, const SensorModel& sensor,
                                      const VisibilityPredictionOptions& options = {});

}  // namespace fleetmap::planner
