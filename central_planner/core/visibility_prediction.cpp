#include "central_planner/core/visibility_prediction.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "central_planner/core/option_checks.hpp"

namespace fleetmap::planner {
namespace {

constexpr const char* kOwner = "visibility prediction";

// The turn at vertex b of the path a -> b -> c, in [0, pi].
double TurnAngle(const geometry::Vec2& a, const geometry::Vec2& b, const geometry::Vec2& c) {
  const geometry::Vec2 u = b - a;
  const geometry::Vec2 v = c - b;
  return std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
}

void AddRingFeatures(const geometry::LabelledRing& ring, double min_angle,
                     std::vector<BoundaryFeature>& out) {
  const std::size_t n = ring.vertices.size();
  if (n < 3 || ring.kinds.size() != n) return;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const geometry::EdgeKind in = ring.kinds[prev];
    const geometry::EdgeKind out_kind = ring.kinds[i];
    const geometry::Vec2& v = ring.vertices[i];
    if (in != out_kind) {
      out.push_back({v, false});
    } else if (in == geometry::EdgeKind::kFull &&
               TurnAngle(ring.vertices[prev], v, ring.vertices[(i + 1) % n]) >= min_angle) {
      out.push_back({v, true});
    }
  }
}

}  // namespace

void Validate(const VisibilityPredictionOptions& options) {
  RequireNonNegative(kOwner, options.min_corner_angle_rad, "min_corner_angle_rad");
  RequireNonNegative(kOwner, options.feature_tolerance_m, "feature_tolerance_m");
  RequireNonNegative(kOwner, options.landmark_tolerance_m, "landmark_tolerance_m");
}

std::vector<BoundaryFeature> BoundaryFeatures(const std::vector<geometry::LabelledPolygon>& map,
                                              const VisibilityPredictionOptions& options) {
  Validate(options);
  std::vector<BoundaryFeature> out;
  for (const geometry::LabelledPolygon& polygon : map) {
    AddRingFeatures(polygon.outer, options.min_corner_angle_rad, out);
    for (const geometry::LabelledRing& hole : polygon.holes) {
      AddRingFeatures(hole, options.min_corner_angle_rad, out);
    }
  }
  return out;
}

bool PredictVisible(const geometry::Pose2& pose, const geometry::Vec2& point,
                    const SegmentIndex& boundary, const SensorModel& sensor, double tolerance_m) {
  const geometry::Vec2 origin = pose.Translation();
  const geometry::Vec2 d = point - origin;
  if (d.norm() > sensor.max_range_m) return false;
  if (!sensor.IsOmnidirectional() && d.norm() > 0.0) {
    const double bearing = geometry::NormalizeAngle(std::atan2(d.y(), d.x()) - pose.theta);
    if (std::abs(bearing) > 0.5 * sensor.fov_rad) return false;
  }
  return boundary.Clear(origin, PullBack(origin, point, tolerance_m));
}

PredictedPerception PredictPerception(const geometry::Pose2& pose,
                                      const std::vector<messages::MapLandmark>& landmarks,
                                      const std::vector<BoundaryFeature>& features,
                                      const SegmentIndex& boundary, const SensorModel& sensor,
                                      const VisibilityPredictionOptions& options) {
  Validate(options);
  Validate(sensor);
  PredictedPerception out;
  for (const messages::MapLandmark& l : landmarks) {
    if (!(l.probability >= 0.0 && l.probability <= 1.0)) {
      throw std::invalid_argument("visibility prediction: landmark probability not in [0, 1]");
    }
    if (PredictVisible(pose, l.position, boundary, sensor, options.landmark_tolerance_m)) {
      out.p.push_back(l.probability);
      out.landmark_ids.push_back(l.landmark_id);
    }
  }
  for (const BoundaryFeature& f : features) {
    if (!PredictVisible(pose, f.point, boundary, sensor, options.feature_tolerance_m)) continue;
    if (f.is_corner) {
      ++out.corners;
    } else {
      ++out.end_points;
    }
  }
  return out;
}

}  // namespace fleetmap::planner
