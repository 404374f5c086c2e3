// Line fitting and local regions on every scan of four real Radish logs (tests/data/laser).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "shared/io/carmen_log.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "tests/unit/perception/synthetic_scan.hpp"

namespace fleetmap::perception {
namespace {

struct LogStats {
  std::size_t scans = 0, ok = 0, no_returns = 0, degenerate = 0, invalid = 0;
  double lines = 0.0, residual = 0.0, corners = 0.0, end_points = 0.0;
};

LocalRegionOptions RealOptions() {
  LocalRegionOptions options;
  options.range_limit_m = 8.0;  // trust free space to 8 m, as the simulated robots do
  return options;
}

LogStats RunLog(const std::string& name, std::size_t svg_scan) {
  const auto scans = io::ReadCarmenLog(std::string(FLEETMAP_TEST_DATA_DIR) + "/laser/" + name);
  const LineFitter fitter;
  const LocalRegionBuilder builder(RealOptions());
  LogStats s;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const LaserScan& scan = scans[i].scan;
    const LineFitResult fit = fitter.Fit(scan);
    const LocalRegion region = builder.Build(scan, fit);
    ++s.scans;
    s.lines += double(fit.NumLines());
    s.residual += fit.MeanRmsResidual();
    s.corners += double(region.corners);
    s.end_points += double(region.end_points);
    if (region.status == RegionStatus::kDegenerate) ++s.degenerate;
    if (region.status == RegionStatus::kNoReturns) ++s.no_returns;
    if (region.status == RegionStatus::kOk) ++s.ok;
    if (region.status != RegionStatus::kDegenerate &&
        geometry::Validate(region.polygon) != geometry::PolygonCheck::kOk)
      ++s.invalid;
    if (i == svg_scan) {
      std::filesystem::create_directories(FLEETMAP_TEST_OUTPUT_DIR);
      const std::string stem = name.substr(0, name.find('-'));
      testing::WriteRegionSvg(std::string(FLEETMAP_TEST_OUTPUT_DIR) + "/local_region_" + stem +
                                  ".svg",
                              scan, fit, region.polygon, 8.5);
    }
  }
  const double n = double(std::max<std::size_t>(s.scans, 1));
  s.lines /= n, s.residual /= n, s.corners /= n, s.end_points /= n;
  std::cout << name << ": scans " << s.scans << ", ok " << s.ok << ", degenerate "
            << s.degenerate << ", lines/scan " << s.lines << ", rms residual " << s.residual
            << " m, corners/scan " << s.corners << ", end points/scan " << s.end_points << "\n";
  ::testing::Test::RecordProperty(name + "_lines_per_scan", std::to_string(s.lines));
  ::testing::Test::RecordProperty(name + "_rms_residual_m", std::to_string(s.residual));
  return s;
}

class RadishScansTest : public ::testing::TestWithParam<const char*> {};

TEST_P(RadishScansTest, EveryRegionIsSimpleAndLinesFitWithinThreeCentimetres) {
  const LogStats s = RunLog(GetParam(), 120);
  ASSERT_GT(s.scans, 100u);
  EXPECT_EQ(s.invalid, 0u);
  EXPECT_EQ(s.ok + s.no_returns + s.degenerate, s.scans);
  EXPECT_LE(s.degenerate, s.scans / 100);  // real indoor scans nearly always give a region
  EXPECT_GT(s.lines, 3.0);
  EXPECT_LT(s.residual, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Logs, RadishScansTest,
                         ::testing::Values("intel-corrected.log.gz", "aces-corrected.log.gz",
                                           "csail-corrected.log.gz",
                                           "freiburg-079-corrected.log.gz"));

}  // namespace
}  // namespace fleetmap::perception
