#include "shared/config/sensor_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "shared/common/errors.hpp"
#include "shared/config/landmark_classes.hpp"

namespace fleetmap::config {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
const std::string kConfigDir = std::string(FLEETMAP_SOURCE_DIR) + "/config";

// Runs `f`, expecting exception type E whose message contains every one of `parts`.
template <typename E, typename F>
void ExpectError(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing '" << *parts.begin() << "'";
  } catch (const E& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
        << "message: " << e.what() << "\nmissing: " << p;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void ExpectConfigError(const std::string& yaml, const std::string& message) {
  ExpectError<ConfigError>([&] { ParseSensorConfig(yaml, "test.yaml"); }, {message});
}

void ExpectInputError(const std::string& yaml, std::initializer_list<std::string> parts) {
  ExpectError<InputError>([&] { ParseSensorConfig(yaml, "test.yaml"); }, parts);
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(FLEETMAP_TEST_OUTPUT_DIR) / "config_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(SensorConfigTest, EveryShippedSensorFileLoadsAndBuildsItsObjects) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kConfigDir + "/sensors")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const SensorConfig c = LoadSensorConfig(entry.path().string());
    EXPECT_NO_THROW(sim::Validate(c.laser));
    EXPECT_NO_THROW(sim::Validate(c.odometry));
    EXPECT_NO_THROW(sim::Validate(c.camera));
    ASSERT_FALSE(c.landmark_classes.empty());
    EXPECT_NO_THROW(perception::LandmarkClassifier(c.landmark_classes, c.classifier));
    ++files;
  }
  EXPECT_GE(files, 2);
}

TEST(SensorConfigTest, DefaultIsThePapersPioneerAndOmniIsUnlimited) {
  const SensorConfig d = LoadSensorConfig(kConfigDir + "/sensors/default.yaml");
  EXPECT_EQ(d.laser.num_beams, 181u);
  EXPECT_NEAR(d.laser.field_of_view_rad, kPi, 1e-12);
  EXPECT_EQ(d.laser.range_max, 8.0);
  EXPECT_EQ(d.laser.range_noise_sigma_m, 0.01);
  EXPECT_NEAR(d.camera.field_of_view_rad, kPi / 3, 1e-12);
  EXPECT_NEAR(d.local_region.corner_min_angle_rad, kPi / 6, 1e-12);
  const SensorConfig o = LoadSensorConfig(kConfigDir + "/sensors/omni_unlimited.yaml");
  EXPECT_NEAR(o.laser.field_of_view_rad, 2 * kPi, 1e-12);
  EXPECT_EQ(o.laser.range_max, 30.0);
}

TEST(SensorConfigTest, ClassesFileHoldsPosterDoorColumn) {
  const auto classes = LoadLandmarkClasses(kConfigDir + "/landmark_classes.yaml");
  ASSERT_EQ(classes.size(), 3u);
  EXPECT_EQ(classes[0].name, "poster");
  EXPECT_EQ(classes[0].known_size_m, 0.6);
  EXPECT_EQ(classes[1].name, "door");
  EXPECT_EQ(classes[1].known_size_m, 0.9);
  EXPECT_EQ(classes[2].name, "column");
  EXPECT_EQ(classes[2].known_size_m, 0.3);
  for (const auto& c : classes) EXPECT_EQ(c.mean.size(), 3);
  // The shipped classes are well separated: each mean is recognised as its own class.
  const perception::LandmarkClassifier classifier(classes);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const auto r = classifier.Classify(Eigen::VectorXd(classes[i].mean));
    EXPECT_EQ(r.best_class, i);
    EXPECT_EQ(r.status, perception::ClassifyStatus::kLandmark);
  }
}

TEST(SensorConfigTest, EmptyTextGivesTheDefaults) {
  const SensorConfig c = ParseSensorConfig("", "empty.yaml");
  EXPECT_EQ(c.laser.num_beams, sim::LaserSimOptions{}.num_beams);
  EXPECT_EQ(c.camera.focal_px, sim::CameraOptions{}.focal_px);
  EXPECT_EQ(c.line_fitter.min_cluster_points, perception::LineFitterOptions{}.min_cluster_points);
  EXPECT_TRUE(c.landmark_classes.empty());
  EXPECT_FALSE(c.robot.safety_margin_m.has_value());
  EXPECT_FALSE(c.robot.narrow_margin_m.has_value());
}

TEST(SensorConfigTest, RobotMarginsAreReadWhenGiven) {
  const SensorConfig c =
      ParseSensorConfig("robot: {safety_margin_m: 0.02, narrow_margin_m: -1}", "robot.yaml");
  ASSERT_TRUE(c.robot.safety_margin_m.has_value());
  EXPECT_DOUBLE_EQ(*c.robot.safety_margin_m, 0.02);
  ASSERT_TRUE(c.robot.narrow_margin_m.has_value());
  EXPECT_DOUBLE_EQ(*c.robot.narrow_margin_m, -1.0);
  EXPECT_DOUBLE_EQ(*LoadSensorConfig(kConfigDir + "/sensors/default.yaml").robot.safety_margin_m,
                   0.05);
}

TEST(SensorConfigTest, EveryFieldIsParsed) {
  const std::string yaml = R"(
laser: {num_beams: 91, field_of_view_rad: 1.5, range_max: 5.5, range_min: 0.1,
        range_noise_sigma_m: 0.03, dropout_probability: 0.1, grid_cell_m: 0.7}
odometry: {alpha1: 0.1, alpha2: 0.2, alpha3: 0.3, alpha4: 0.4}
camera: {field_of_view_deg: 90, max_range_m: 4, min_range_m: 0.2, focal_px: 600,
         feature_noise_sigma: 0.2, bearing_noise_sigma_rad: 0.03, size_noise_sigma_px: 2,
         min_size_px: 6, occlusion_tolerance_m: 0.02, solid_classes: [pillar, tree]}
landmarks:
  threshold: 0.9
  max_mahalanobis: 4.5
  classes:
    - {name: a, known_size_m: 0.5, prior: 2, mean: [0, 1], sigma: [0.1, 0.2]}
    - {name: b, known_size_m: 0.7, mean: [1, 0], covariance: [[1, 0.5], [0.5, 2]]}
line_fitter: {cluster_gap_m: 0.3, cluster_gap_ratio: 4, min_cluster_points: 5,
              split_distance_m: 0.07, min_line_points: 4}
local_region: {range_limit_m: 5, arc_step_deg: 10, corner_min_angle_rad: 0.4, depth_step_m: 0.2,
               min_obstacle_width_m: 0.15}
)";
  const SensorConfig c = ParseSensorConfig(yaml, "all.yaml");
  EXPECT_EQ(c.laser.num_beams, 91u);
  EXPECT_EQ(c.laser.field_of_view_rad, 1.5);
  EXPECT_EQ(c.laser.range_max, 5.5);
  EXPECT_EQ(c.laser.range_min, 0.1);
  EXPECT_EQ(c.laser.range_noise_sigma_m, 0.03);
  EXPECT_EQ(c.laser.dropout_probability, 0.1);
  EXPECT_EQ(c.laser.grid_cell_m, 0.7);
  EXPECT_EQ(c.odometry.alpha1, 0.1);
  EXPECT_EQ(c.odometry.alpha2, 0.2);
  EXPECT_EQ(c.odometry.alpha3, 0.3);
  EXPECT_EQ(c.odometry.alpha4, 0.4);
  EXPECT_NEAR(c.camera.field_of_view_rad, kPi / 2, 1e-12);
  EXPECT_EQ(c.camera.max_range_m, 4.0);
  EXPECT_EQ(c.camera.min_range_m, 0.2);
  EXPECT_EQ(c.camera.focal_px, 600.0);
  EXPECT_EQ(c.camera.feature_noise_sigma, 0.2);
  EXPECT_EQ(c.camera.bearing_noise_sigma_rad, 0.03);
  EXPECT_EQ(c.camera.size_noise_sigma_px, 2.0);
  EXPECT_EQ(c.camera.min_size_px, 6.0);
  EXPECT_EQ(c.camera.occlusion_tolerance_m, 0.02);
  EXPECT_EQ(c.camera.solid_classes, (std::vector<std::string>{"pillar", "tree"}));
  EXPECT_EQ(c.classifier.threshold, 0.9);
  EXPECT_EQ(c.classifier.max_mahalanobis, 4.5);
  ASSERT_EQ(c.landmark_classes.size(), 2u);
  EXPECT_EQ(c.landmark_classes[0].prior, 2.0);
  EXPECT_NEAR(c.landmark_classes[0].covariance(1, 1), 0.04, 1e-15);
  EXPECT_EQ(c.landmark_classes[1].covariance(0, 1), 0.5);
  EXPECT_EQ(c.landmark_classes[1].known_size_m, 0.7);
  EXPECT_EQ(c.line_fitter.cluster_gap_m, 0.3);
  EXPECT_EQ(c.line_fitter.cluster_gap_ratio, 4.0);
  EXPECT_EQ(c.line_fitter.min_cluster_points, 5u);
  EXPECT_EQ(c.line_fitter.split_distance_m, 0.07);
  EXPECT_EQ(c.line_fitter.min_line_points, 4u);
  EXPECT_EQ(c.local_region.range_limit_m, 5.0);
  EXPECT_NEAR(c.local_region.arc_step_rad, kPi / 18, 1e-12);
  EXPECT_EQ(c.local_region.corner_min_angle_rad, 0.4);
  EXPECT_EQ(c.local_region.depth_step_m, 0.2);
  EXPECT_EQ(c.local_region.min_obstacle_width_m, 0.15);
}

TEST(SensorConfigTest, RangeErrorsNameFileKeyAndValue) {
  ExpectConfigError("laser: {num_beams: 1}", "test.yaml: laser.num_beams: must be >= 2, got 1");
  ExpectConfigError("laser: {field_of_view_deg: 400}",
                    "test.yaml: laser.field_of_view_deg: must be in (0, 360], got 400");
  ExpectConfigError("laser: {field_of_view_rad: 0}", "laser.field_of_view_rad: must be in (0, 6.28");
  ExpectConfigError("laser: {range_noise_sigma_m: -0.1}",
                    "test.yaml: laser.range_noise_sigma_m: must be >= 0, got -0.1");
  ExpectConfigError("laser: {dropout_probability: 1.5}",
                    "laser.dropout_probability: must be in [0, 1], got 1.5");
  ExpectConfigError("laser: {range_max: 4, range_min: 5}", "laser.range_min: must be < range_max (4), got 5");
  ExpectConfigError("odometry: {alpha3: -1}", "odometry.alpha3: must be >= 0, got -1");
  ExpectConfigError("camera: {focal_px: 0}", "camera.focal_px: must be > 0, got 0");
  ExpectConfigError("landmarks: {threshold: 1.2}", "landmarks.threshold: must be in [0, 1], got 1.2");
  ExpectConfigError("line_fitter: {min_line_points: 1}", "line_fitter.min_line_points: must be >= 2, got 1");
  ExpectConfigError("local_region: {arc_step_deg: 0}", "local_region.arc_step_deg: must be in (0, 180], got 0");
  ExpectConfigError("local_region: {depth_step_m: -0.1}", "local_region.depth_step_m: must be >= 0, got -0.1");
  ExpectConfigError("local_region: {min_obstacle_width_m: -1}",
                    "local_region.min_obstacle_width_m: must be >= 0, got -1");
  ExpectConfigError("robot: {safety_margin_m: -0.01}",
                    "test.yaml: robot.safety_margin_m: must be in [0, 1], got -0.01");
  ExpectConfigError("robot: {narrow_margin_m: 1.5}",
                    "robot.narrow_margin_m: must be in [-1, 1], got 1.5");
  ExpectConfigError("robot: {safety_margin_m: 2}",
                    "robot.safety_margin_m: must be in [0, 1], got 2");
}

TEST(SensorConfigTest, UnknownKeysAndWrongTypesNameTheKeyAndLine) {
  ExpectInputError("laser:\n  num_beam: 181\n", {"test.yaml:2: laser.num_beam: unknown key", "num_beams"});
  ExpectInputError("lasers: {}\n", {"test.yaml:1: lasers: unknown key"});
  ExpectInputError("laser:\n  num_beams: abc\n", {"test.yaml:2: laser.num_beams: expected an integer, got 'abc'"});
  ExpectInputError("laser: {num_beams: 1.5}", {"laser.num_beams: expected an integer"});
  ExpectInputError("laser: {range_max: .nan}", {"laser.range_max: expected a finite number"});
  ExpectInputError("laser: 5", {"laser: expected a mapping"});
  ExpectInputError("- 1\n- 2\n", {"document: expected a mapping"});
  ExpectInputError("laser: {field_of_view_deg: 90, field_of_view_rad: 1}", {"not both"});
  ExpectInputError("camera: {solid_classes: column}", {"camera.solid_classes: expected a list"});
  ExpectInputError("laser: [1, 2\n", {"test.yaml", "invalid YAML"});
  ExpectError<InputError>([] { LoadSensorConfig("/nonexistent/x.yaml"); }, {"/nonexistent/x.yaml", "cannot open"});
}

TEST(SensorConfigTest, ClassErrorsNameTheClassAndField) {
  const auto classes = [](const std::string& items) { return "landmarks:\n  classes:\n" + items; };
  ExpectConfigError(classes("    - {name: a, known_size_m: 1, mean: [0, 0], sigma: [1, 0]}\n"),
                    "test.yaml: landmarks.classes[0].sigma[1]: must be > 0, got 0");
  ExpectConfigError(classes("    - {name: a, known_size_m: 1, mean: [0, 0], sigma: [1]}\n"),
                    "landmarks.classes[0].sigma: must have 2 entries");
  ExpectConfigError(classes("    - {name: a, known_size_m: 1, mean: [0, 0], covariance: [[1, 2], [2, 1]]}\n"),
                    "landmarks.classes[0].covariance: is not positive definite");
  ExpectConfigError(classes("    - {name: a, known_size_m: 1, mean: [0, 0], sigma: [1, 1]}\n"
                            "    - {name: b, known_size_m: 1, mean: [0], sigma: [1]}\n"),
                    "landmarks.classes[1].mean: has 1 features, class 'a' has 2");
  ExpectConfigError(classes("    - {name: a, known_size_m: 1, mean: [0], sigma: [1]}\n"
                            "    - {name: a, known_size_m: 1, mean: [1], sigma: [1]}\n"),
                    "landmarks.classes[1].name: duplicate class name 'a'");
  ExpectConfigError(classes("    - {name: a, known_size_m: -1, mean: [0], sigma: [1]}\n"),
                    "landmarks.classes[0].known_size_m: must be > 0, got -1");
  ExpectInputError(classes("    - {name: a, mean: [0], sigma: [1]}\n"), {"landmarks.classes[0].known_size_m: is required"});
  ExpectInputError(classes("    - {name: a, known_size_m: 1, mean: [0], sigma: [1], covariance: [[1]]}\n"),
                   {"exactly one of sigma or covariance"});
  ExpectInputError(classes("    - {name: a, known_size_m: 1, mean: [0], sigma: [1], colour: red}\n"),
                   {"landmarks.classes[0].colour: unknown key"});
  ExpectInputError(classes("    - {name: a, known_size_m: 1, mean: [0, x], sigma: [1, 1]}\n"),
                   {"landmarks.classes[0].mean[1]: expected a finite number, got 'x'"});
}

TEST(SensorConfigTest, ClassesFileIsResolvedBesideTheConfigAndItsErrorsNameIt) {
  WriteFile("classes_ok.yaml", "classes:\n  - {name: a, known_size_m: 1, mean: [0], sigma: [1]}\n");
  const std::string good = WriteFile("good.yaml", "landmarks: {classes_file: classes_ok.yaml}\n");
  EXPECT_EQ(LoadSensorConfig(good).landmark_classes.size(), 1u);
  const std::string bad_classes = WriteFile("classes_bad.yaml", "classes:\n  - {name: a, known_size_m: 0, mean: [0], sigma: [1]}\n");
  const std::string bad = WriteFile("bad.yaml", "landmarks: {classes_file: classes_bad.yaml}\n");
  ExpectError<ConfigError>([&] { LoadSensorConfig(bad); }, {bad_classes + ": classes[0].known_size_m: must be > 0, got 0"});
  const std::string missing = WriteFile("missing.yaml", "landmarks:\n  classes_file: nowhere.yaml\n");
  ExpectError<InputError>([&] { LoadSensorConfig(missing); }, {missing + ":2: landmarks.classes_file: cannot open", "nowhere.yaml"});
  ExpectInputError("landmarks: {classes_file: x.yaml, classes: []}", {"not both"});
  ExpectError<InputError>([] { ParseLandmarkClasses("other: 1\n", "c.yaml"); }, {"c.yaml", "classes: is required"});
}

}  // namespace
}  // namespace fleetmap::config
