#include "shared/io/carmen_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
