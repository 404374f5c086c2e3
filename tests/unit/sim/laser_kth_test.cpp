// The laser simulator on the real KTH floor plans shipped in config/worlds/kth (Aydemir,
// Jensfelt, Folkesson, IROS 2012), loaded by the world library's Gazebo loader.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "shared/sim/laser_simulator.hpp"
#include "shared/world/load_world.hpp"
#include "tests/unit/sim/test_worlds.hpp"

namespace fleetmap::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kKthDir = fs::path(FLEETMAP_SOURCE_DIR) / "config/worlds/kth";

std::vector<fs::path> KthWorlds() {
  std::vector<fs::path> out;
  if (!fs::is_directory(kKthDir)) return out;
  for (const auto& e : fs::directory_iterator(kKthDir))
    if (e.path().extension() == ".world") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Random poses in free space: inside the bounds and in no obstacle.
std::vector<geometry::Pose2> FreePoses(const world::World& w, std::size_t n, Rng& rng) {
  const geometry::Box2 box = geometry::BoundingBox(w.obstacles);
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
  std::uniform_real_distribution<double> ua(-3.14159, 3.14159);
  std::vector<geometry::Pose2> poses;
  while (poses.size() < n) {
    const geometry::Vec2 p(ux(rng), uy(rng));
    if (!geometry::Contains(w.obstacles, p)) poses.push_back({p.x(), p.y(), ua(rng)});
  }
  return poses;
}

TEST(LaserKthTest, GridEqualsBruteForceOnEveryKthFloor) {
  const auto files = KthWorlds();
  if (files.empty()) GTEST_SKIP() << "no KTH worlds in " << kKthDir;
  LaserSimOptions o;
  o.range_noise_sigma_m = 0.0;
  Rng rng = MakeRng(2012);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    const world::World w = world::LoadWorld(f.string());
    const auto segments = w.Segments();
    const LaserSimulator laser(w, o);
    int hits = 0;
    for (const geometry::Pose2& p : FreePoses(w, 40, rng)) {
      const perception::LaserScan scan = laser.Scan(p, rng, 0.0);
      for (std::size_t i = 0; i < scan.size(); ++i) {
        const double bearing = p.theta + scan.Angle(i);
        const double expected = testing::BruteForceCast(segments, p.Translation(), bearing, 8.0);
        ASSERT_EQ(laser.CastRay(p.Translation(), bearing, 8.0), expected) << "beam " << i;
        // Noise-free readings are the cast clamped to range_min.
        ASSERT_EQ(scan.ranges[i], std::max(expected, o.range_min)) << "beam " << i;
        hits += expected < 8.0;
      }
    }
    EXPECT_GT(hits, 40 * 181 / 4);
  }
}

// Reports rays per second on the largest floor (no time assert).
TEST(LaserKthTest, ThroughputOnTheLargestKthFloor) {
  const fs::path f = kKthDir / "0510035520_A_40_1_103.world";
  if (!fs::exists(f)) GTEST_SKIP() << "missing " << f;
  const world::World w = world::LoadWorld(f.string());
  Rng rng = MakeRng(7);
  const auto poses = FreePoses(w, 3000, rng);
  for (const double cell : {0.0, 0.5, 1.0, 2.0}) {
    LaserSimOptions o;
    o.grid_cell_m = cell;
    const LaserSimulator laser(w, o);
    const auto t0 = std::chrono::steady_clock::now();
    double returns = 0;
    for (const auto& p : poses)
      for (double r : laser.Scan(p, rng, 0.0).ranges) returns += r < o.range_max;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ perf ] KTH %s: %zu segments, cell %.2f m (%zux%zu, %zu entries): "
                "%.3g rays/s, %.0f scans/s (181 beams), %.0f%% returns\n",
                f.filename().c_str(), laser.grid().segments().size(), laser.grid().cell_size(),
                laser.grid().cols(), laser.grid().rows(), laser.grid().NumEntries(),
                181.0 * double(poses.size()) / s, double(poses.size()) / s,
                100.0 * returns / (181.0 * double(poses.size())));
    EXPECT_GT(returns, 0.0);
  }
  const auto segments = w.Segments();
  const auto t0 = std::chrono::steady_clock::now();
  double sum = 0;
  for (std::size_t k = 0; k < 100; ++k)
    for (int i = 0; i < 181; ++i)
      sum += testing::BruteForceCast(segments, poses[k].Translation(), poses[k].theta + i * 0.01745, 8.0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ perf ] brute force over all segments: %.3g rays/s\n", 181.0 * 100 / s);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace fleetmap::sim
