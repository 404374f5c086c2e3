#include "shared/io/carmen_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/common/errors.hpp"

namespace fleetmap::io {
namespace {

const std::string kDataDir = FLEETMAP_TEST_DATA_DIR;

std::string Flaser(int n, double r, const std::string& tail = "1 2 0.5 1 2 0.5 10.0 host 10.0") {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + std::to_string(r);
  return line + " " + tail + "\n";
}

TEST(CarmenLogTest, ParsesScanPoseAndBeamGeometry) {
  const auto scans = ParseCarmenLog("# comment\nODOM 0 0 0 0 0 0 0 h 0\n" + Flaser(5, 2.0), "mem");
  ASSERT_EQ(scans.size(), 1u);
  const auto& s = scans[0];
  EXPECT_EQ(s.scan.size(), 5u);
  EXPECT_EQ(s.line_number, 3u);
  EXPECT_DOUBLE_EQ(s.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(s.pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(s.scan.stamp, 10.0);
  EXPECT_NEAR(s.scan.Angle(0), -M_PI / 2, 1e-12);
  EXPECT_NEAR(s.scan.Angle(4), M_PI / 2, 1e-12);
}

// CARMEN's reading of SICK sweeps (carmen_laser_get_angle_increment): 180 and 360 beams are
// the 1 and 0.5 degree sweeps without their last beam; 181 and 361 span the full 180 degrees.
TEST(CarmenLogTest, BeamLayoutFollowsCarmenSickSteps) {
  const double deg = M_PI / 180.0;
  const auto last_angle = [](int n, const CarmenReadOptions& o) {
    const auto scans = ParseCarmenLog(Flaser(n, 2.0), "mem", o);
    EXPECT_NEAR(scans[0].scan.Angle(0), -M_PI / 2, 1e-12) << n << " beams";
    return scans[0].scan.Angle(std::size_t(n - 1));
  };
  const CarmenReadOptions carmen;
  EXPECT_NEAR(last_angle(180, carmen), 89.0 * deg, 1e-12);
  EXPECT_NEAR(last_angle(181, carmen), 90.0 * deg, 1e-12);
  EXPECT_NEAR(last_angle(360, carmen), 89.5 * deg, 1e-12);
  EXPECT_NEAR(last_angle(361, carmen), 90.0 * deg, 1e-12);
  EXPECT_NEAR(CarmenAngleIncrement(180), deg, 1e-15);
  EXPECT_NEAR(CarmenAngleIncrement(360), 0.5 * deg, 1e-15);
  EXPECT_NEAR(CarmenAngleIncrement(100), M_PI / 99.0, 1e-15);
  EXPECT_EQ(CarmenAngleIncrement(1), 0.0);
  CarmenReadOptions span;
  span.beam_layout = CarmenBeamLayout::kSpanFieldOfView;
  EXPECT_NEAR(last_angle(180, span), 90.0 * deg, 1e-12);
  EXPECT_NEAR(last_angle(360, span), 90.0 * deg, 1e-12);
  span.field_of_view_rad = M_PI / 2;
  const auto narrow = ParseCarmenLog(Flaser(91, 2.0), "mem", span);
  EXPECT_NEAR(narrow[0].scan.Angle(0), -M_PI / 4, 1e-12);
  EXPECT_NEAR(narrow[0].scan.Angle(90), M_PI / 4, 1e-12);
  CarmenReadOptions bad;
  bad.field_of_view_rad = 0.0;
  EXPECT_THROW(ParseCarmenLog(Flaser(5, 1.0), "mem", bad), std::invalid_argument);
  bad.field_of_view_rad = std::nan("");
  EXPECT_THROW(CarmenAngleIncrement(5, bad), std::invalid_argument);
  bad.field_of_view_rad = 7.0;
  EXPECT_THROW(CarmenAngleIncrement(5, bad), std::invalid_argument);
}

TEST(CarmenLogTest, ReportsFileAndLineOnMalformedInput) {
  try {
    ParseCarmenLog(Flaser(3, 1.0) + "FLASER 3 1 1 x 0 0 0 0 0 0 0 h 0\n", "bad.log");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.log:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseCarmenLog("FLASER 10 1 2 3\n", "short.log"), InputError);
  EXPECT_THROW(ParseCarmenLog("FLASER -4 1 2 3\n", "neg.log"), InputError);
  EXPECT_THROW(ParseCarmenLog("ODOM 0 0 0\n", "empty.log"), InputError);
  EXPECT_THROW(ReadCarmenLog(kDataDir + "/laser/does-not-exist.log"), InputError);
}

TEST(CarmenLogTest, ReadsRealGzippedIntelLog) {
  const auto scans = ReadCarmenLog(kDataDir + "/laser/intel-corrected.log.gz");
  EXPECT_EQ(scans.size(), 910u);
  EXPECT_EQ(scans.front().scan.size(), 180u);
  EXPECT_NEAR(scans.front().scan.angle_increment, M_PI / 180.0, 1e-15);
  // The sensor maximum marks "no return": some beams must be flagged so, most must not.
  std::size_t returns = 0, beams = 0;
  for (const auto& s : scans)
    for (std::size_t i = 0; i < s.scan.size(); ++i, ++beams) returns += s.scan.IsReturn(i);
  EXPECT_GT(returns, beams / 2);
  EXPECT_LT(returns, beams);
}

TEST(CarmenLogTest, MaxScansLimitsReading) {
  CarmenReadOptions options;
  options.max_scans = 7;
  EXPECT_EQ(ReadCarmenLog(kDataDir + "/laser/csail-corrected.log.gz", options).size(), 7u);
}

}  // namespace
}  // namespace fleetmap::io
