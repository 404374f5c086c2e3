// Paths on a real floor: KTH floor plan 50041193 (Aydemir et al., IROS 2012), shipped in
// config/worlds/kth/ (origin and licence in config/worlds/kth/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/segment_inside.hpp"
#include "central_planner/core/visibility_graph.hpp"
#include "shared/common/rng.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace fleetmap::planner {
namespace {

using geometry::Vec2;

constexpr double kRadius = 0.25;

class KthFloorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const world::World w =
        world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/50041193.world");
    const auto starts = world::PickStartPoses(w, 1, kRadius, 3);
    ASSERT_EQ(starts.size(), 1u);
    region_ = new geometry::MultiPolygon(
        ComputeSafeRegion(world::ReachableFreeSpace(w, starts, kRadius), SafeRegionOptions{}));
  }
  static void TearDownTestSuite() { delete region_; }

  // `count` seeded points of the safe region.
  static std::vector<Vec2> Points(std::size_t count, std::uint64_t seed) {
    const RegionIndex index(*region_);
    const geometry::Box2 box = index.Bounds();
    Rng rng = MakeRng(seed);
    std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
    std::vector<Vec2> points;
    while (points.size() < count) {
      const Vec2 p(ux(rng), uy(rng));
      if (index.Contains(p)) points.push_back(p);
    }
    return points;
  }

  static geometry::MultiPolygon* region_;
};

geometry::MultiPolygon* KthFloorTest::region_ = nullptr;

TEST_F(KthFloorTest, EveryPathAdmissibleAndOmplNeverShorter) {
  ASSERT_FALSE(region_->empty());
  const VisibilityGraphPlanner graph(*region_);
  EXPECT_GT(graph.NodeCount(), 10u);
  PathPlannerOptions options;
  options.kind = PathPlannerKind::kOmplRrtConnect;
  options.ompl_time_limit_s = 0.5;
  const auto ompl = MakePathPlanner(*region_, options);
  const std::vector<Vec2> points = Points(40, 5);
  int found = 0, ompl_found = 0;
  for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
    const PathResult g = graph.ShortestPath(points[k], points[k + 1]);
    const PathResult o = ompl->ShortestPath(points[k], points[k + 1]);
    if (g.ok()) {
      ++found;
      EXPECT_TRUE(IsAdmissible(*region_, g.waypoints)) << "graph pair " << k;
      EXPECT_NEAR(graph.PathLengths(points[k], {points[k + 1]})[0], g.length_m, 1e-6);
    }
    if (o.ok()) {
      ++ompl_found;
      EXPECT_TRUE(g.ok()) << "OMPL found a path the graph missed, pair " << k;
      EXPECT_TRUE(IsAdmissible(*region_, o.waypoints)) << "OMPL pair " << k;
      if (g.ok()) {
        EXPECT_GE(o.length_m, g.length_m - 1e-6) << "pair " << k;
      }
    }
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(ompl_found, 5);
}

// PathLengths prunes goal candidates by key order and node buckets; it must give exactly what
// one ShortestPath per goal gives (the A* over the goal's visible nodes), for reachable goals
// and for goals outside the region alike.
TEST_F(KthFloorTest, PathLengthsEqualsShortestPathOnSeededGoals) {
  const VisibilityGraphPlanner graph(*region_);
  const RegionIndex index(*region_);
  const std::vector<Vec2> starts = Points(3, 11);
  std::vector<Vec2> goals = Points(100, 12);
  Rng rng = MakeRng(13);
  std::uniform_real_distribution<double> ux(index.Bounds().min.x(), index.Bounds().max.x());
  std::uniform_real_distribution<double> uy(index.Bounds().min.y(), index.Bounds().max.y());
  int outside = 0;
  while (outside < 10) {
    const Vec2 p(ux(rng), uy(rng));
    if (!index.Contains(p)) goals.push_back(p), ++outside;
  }
  int found = 0;
  for (const Vec2& start : starts) {
    const std::vector<double> lengths = graph.PathLengths(start, goals);
    ASSERT_EQ(lengths.size(), goals.size());
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const PathResult r = graph.ShortestPath(start, goals[g]);
      if (r.ok()) {
        ++found;
        EXPECT_NEAR(lengths[g], r.length_m, 1e-6) << "goal " << g;
      } else {
        EXPECT_TRUE(std::isinf(lengths[g])) << "goal " << g << " " << ToString(r.status);
      }
    }
  }
  EXPECT_GT(found, 250);  // 300 goals inside, one connected region
}

}  // namespace
}  // namespace fleetmap::planner
