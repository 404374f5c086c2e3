#include "shared/config/sensor_config.hpp"

#include <filesystem>
#include <numbers>
#include <system_error>

#include "shared/common/errors.hpp"
#include "shared/config/landmark_classes.hpp"
#include "shared/config/yaml_fields.hpp"

namespace fleetmap::config {
namespace {

using detail::Fields;
using detail::FormatValue;
using detail::Range;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

void ReadLaser(Fields& f, sim::LaserSimOptions& o) {
  o.num_beams = std::size_t(f.Integer("num_beams", (long long)o.num_beams, Range::AtLeast(2)));
  o.field_of_view_rad = f.Angle("field_of_view", o.field_of_view_rad, Range::OpenClosed(0, kTwoPi));
  o.range_max = f.Number("range_max", o.range_max, Range::Above(0.0));
  o.range_min = f.Number("range_min", o.range_min, Range::AtLeast(0.0));
  if (o.range_min >= o.range_max)
    f.Fail("range_min", "must be < range_max (" + FormatValue(o.range_max) + "), got " + FormatValue(o.range_min));
  o.range_noise_sigma_m = f.Number("range_noise_sigma_m", o.range_noise_sigma_m, Range::AtLeast(0.0));
  o.dropout_probability = f.Number("dropout_probability", o.dropout_probability, Range::Closed(0, 1));
  o.grid_cell_m = f.Number("grid_cell_m", o.grid_cell_m, Range::AtLeast(0.0));
}

void ReadOdometry(Fields& f, sim::OdometryOptions& o) {
  o.alpha1 = f.Number("alpha1", o.alpha1, Range::AtLeast(0.0));
  o.alpha2 = f.Number("alpha2", o.alpha2, Range::AtLeast(0.0));
  o.alpha3 = f.Number("alpha3", o.alpha3, Range::AtLeast(0.0));
  o.alpha4 = f.Number("alpha4", o.alpha4, Range::AtLeast(0.0));
}

void ReadCamera(Fields& f, sim::CameraOptions& o) {
  o.field_of_view_rad = f.Angle("field_of_view", o.field_of_view_rad, Range::OpenClosed(0, kTwoPi));
  o.max_range_m = f.Number("max_range_m", o.max_range_m, Range::Above(0.0));
  o.min_range_m = f.Number("min_range_m", o.min_range_m, Range::AtLeast(0.0));
  if (o.min_range_m >= o.max_range_m)
    f.Fail("min_range_m", "must be < max_range_m (" + FormatValue(o.max_range_m) + "), got " + FormatValue(o.min_range_m));
  o.focal_px = f.Number("focal_px", o.focal_px, Range::Above(0.0));
  o.feature_noise_sigma = f.Number("feature_noise_sigma", o.feature_noise_sigma, Range::AtLeast(0.0));
  o.bearing_noise_sigma_rad = f.Angle("bearing_noise_sigma", o.bearing_noise_sigma_rad, Range::AtLeast(0.0));
  o.size_noise_sigma_px = f.Number("size_noise_sigma_px", o.size_noise_sigma_px, Range::AtLeast(0.0));
  o.min_size_px = f.Number("min_size_px", o.min_size_px, Range::AtLeast(0.0));
  o.occlusion_tolerance_m = f.Number("occlusion_tolerance_m", o.occlusion_tolerance_m, Range::AtLeast(0.0));
  o.solid_classes = f.Strings("solid_classes", o.solid_classes);
}

void ReadLineFitter(Fields& f, perception::LineFitterOptions& o) {
  o.cluster_gap_m = f.Number("cluster_gap_m", o.cluster_gap_m, Range::Above(0.0));
  o.cluster_gap_ratio = f.Number("cluster_gap_ratio", o.cluster_gap_ratio, Range::AtLeast(0.0));
  o.min_cluster_points = std::size_t(f.Integer("min_cluster_points", (long long)o.min_cluster_points, Range::AtLeast(2)));
  o.split_distance_m = f.Number("split_distance_m", o.split_distance_m, Range::Above(0.0));
  o.min_line_points = std::size_t(f.Integer("min_line_points", (long long)o.min_line_points, Range::AtLeast(2)));
}

void ReadRobot(Fields& f, RobotBodyConfig& o) {
  if (f.Has("safety_margin_m"))
    o.safety_margin_m = f.Number("safety_margin_m", 0.0, Range::Closed(0.0, 1.0));
  if (f.Has("narrow_margin_m"))
    o.narrow_margin_m = f.Number("narrow_margin_m", 0.0, Range::Closed(-1.0, 1.0));
}

void ReadLocalRegion(Fields& f, perception::LocalRegionOptions& o) {
  o.range_limit_m = f.Number("range_limit_m", o.range_limit_m, Range::AtLeast(0.0));
  o.arc_step_rad = f.Angle("arc_step", o.arc_step_rad, Range::OpenClosed(0, std::numbers::pi));
  o.corner_min_angle_rad = f.Angle("corner_min_angle", o.corner_min_angle_rad, Range::Closed(0, std::numbers::pi));
  o.depth_step_m = f.Number("depth_step_m", o.depth_step_m, Range::AtLeast(0.0));
  o.min_obstacle_width_m =
      f.Number("min_obstacle_width_m", o.min_obstacle_width_m, Range::AtLeast(0.0));
}

void ReadLandmarks(Fields& f, SensorConfig& c) {
  c.classifier.threshold = f.Number("threshold", c.classifier.threshold, Range::Closed(0, 1));
  c.classifier.max_mahalanobis = f.Number("max_mahalanobis", c.classifier.max_mahalanobis, Range::AtLeast(0.0));
  const std::string file = f.String("classes_file", "");
  if (!file.empty() && f.Has("classes")) f.FailInput("classes", "give classes or classes_file, not both");
  if (file.empty()) {
    c.landmark_classes = detail::ReadClassList(f, "classes");
    return;
  }
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(f.source()).parent_path() / p;
  const std::string path = p.lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) f.FailInput("classes_file", "cannot open '" + path + "'");
  c.landmark_classes = LoadLandmarkClasses(path);  // its errors name the classes file
}

template <typename Options, typename Reader>
void ReadSection(Fields& root, const char* key, Options& options, Reader read) {
  if (auto section = root.Section(key)) {
    read(*section, options);
    section->Finish();
  }
}

}  // namespace

SensorConfig ParseSensorConfig(const std::string& yaml_text, const std::string& source) {
  Fields root = detail::ParseDocument(yaml_text, source);
  SensorConfig c;
  ReadSection(root, "robot", c.robot, ReadRobot);
  ReadSection(root, "laser", c.laser, ReadLaser);
  ReadSection(root, "odometry", c.odometry, ReadOdometry);
  ReadSection(root, "camera", c.camera, ReadCamera);
  ReadSection(root, "landmarks", c, ReadLandmarks);
  ReadSection(root, "line_fitter", c.line_fitter, ReadLineFitter);
  ReadSection(root, "local_region", c.local_region, ReadLocalRegion);
  root.Finish();
  return c;
}

SensorConfig LoadSensorConfig(const std::string& path) {
  return ParseSensorConfig(detail::ReadFile(path), path);
}

}  // namespace fleetmap::config
