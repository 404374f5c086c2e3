// Paths on a real floor: KTH floor plan 50041193 (Aydemir et al., IROS 2012), shipped in
// config/worlds/kth/ (origin and licence in config/worlds/kth/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <utility>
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

// The safe region of a real exploration (tests/data/planner/README.md): the goal lies in a
// pocket whose nodes, taken from the simplified copy of this 8000-vertex region, have no
// bitangent edge out. The tangent-only search found no path either way; a path must exist
// (the run had reached both points) and be admissible.
TEST(KthExplorationRegion, APocketWithoutBitangentEdgesOutIsStillReached) {
  std::ifstream in(std::string(FLEETMAP_SOURCE_DIR) +
                   "/tests/data/planner/safe_region_0510035520_step386.txt");
  ASSERT_TRUE(in.good());
  std::string word;
  Vec2 start, goal;
  in >> word >> start.x() >> start.y() >> word >> goal.x() >> goal.y();
  geometry::MultiPolygon region;
  std::size_t rings = 0;
  while (in >> word) {
    if (word == "polygon") {
      region.emplace_back();
      rings = 0;
      continue;
    }
    ASSERT_EQ(word, "ring");
    ASSERT_FALSE(region.empty());
    std::size_t n = 0;
    in >> n;
    geometry::Ring ring(n);
    for (Vec2& v : ring) in >> v.x() >> v.y();
    ASSERT_TRUE(in.good());
    if (rings++ == 0) region.back().outer = std::move(ring);
    else region.back().holes.push_back(std::move(ring));
  }
  ASSERT_EQ(region.size(), 7u);
  const VisibilityGraphPlanner graph(region);
  for (const auto& [from, to] : {std::pair{start, goal}, std::pair{goal, start}}) {
    const PathResult r = graph.ShortestPath(from, to);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_TRUE(IsAdmissible(region, r.waypoints));
    EXPECT_EQ(r.waypoints.front(), from);
    EXPECT_EQ(r.waypoints.back(), to);
    EXPECT_GT(r.length_m, (to - from).norm());
  }
}

// RegionIndex::Contains counts crossings from p to its cell's centre, whose parity is kept
// from the crossings along the cell's row: on the safe region of a real floor it must answer
// as the ring-by-ring test everywhere, points in walls, holes and outside included.
TEST_F(KthFloorTest, ContainsAgreesWithTheRingTestEverywhere) {
  const RegionIndex index(*region_);
  const geometry::Box2 box = index.Bounds();
  std::vector<geometry::Segment> edges;
  const auto add_ring = [&edges](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges.push_back(geometry::Edge(ring, i));
  };
  for (const geometry::Polygon& polygon : *region_) {
    add_ring(polygon.outer);
    for (const geometry::Ring& hole : polygon.holes) add_ring(hole);
  }
  Rng rng = MakeRng(17);
  std::uniform_real_distribution<double> ux(box.min.x() - 1.0, box.max.x() + 1.0),
      uy(box.min.y() - 1.0, box.max.y() + 1.0);
  int inside = 0, compared = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    double clearance = std::numeric_limits<double>::infinity();
    for (const geometry::Segment& e : edges)
      clearance = std::min(clearance, geometry::DistanceToSegment(p, e));
    if (clearance < 1e-6) continue;  // on the boundary both say inside, by different rules
    const bool expected = geometry::Contains(*region_, p);
    ASSERT_EQ(index.Contains(p), expected) << p.transpose();
    inside += expected;
    ++compared;
  }
  EXPECT_GT(compared, 19000);
  EXPECT_GT(inside, 2000);
  EXPECT_LT(inside, compared - 2000);
}

}  // namespace
}  // namespace fleetmap::planner
