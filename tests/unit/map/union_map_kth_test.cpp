// UnionMap on 200 real-pipeline regions along a route through a KTH floor plan: the union
// stays inside the free space, its rings are simple, its size follows the building, FULL
// edges lie on true walls and FREE edges on the border of what was seen.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "shared/geometry/polygon_ops.hpp"
#include "shared/map/union_map.hpp"
#include "shared/world/reachable_space.hpp"
#include "tests/unit/map/route_regions.hpp"

namespace fleetmap::map {
namespace {

constexpr const char* kWorld = "config/worlds/kth/0510034859_A-40.world";

double DistanceToWalls(const std::vector<geometry::Segment>& walls, const geometry::Vec2& p) {
  double best = 1e9;
  for (const auto& w : walls) best = std::min(best, geometry::DistanceToSegment(p, w));
  return best;
}

// How far p lies inside the region's outer ring (distance to its nearest edge).
double Depth(const geometry::LabelledPolygon& region, const geometry::Vec2& p) {
  double depth = 1e9;
  for (std::size_t k = 0; k < region.outer.vertices.size(); ++k)
    depth = std::min(depth, geometry::DistanceToSegment(p, geometry::Edge(region.outer.vertices, k)));
  return depth;
}

class UnionMapKthTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { route_ = new testing::RouteRegions(testing::MakeRouteRegions(kWorld, 200, 7)); }
  static void TearDownTestSuite() { delete route_; }
  static testing::RouteRegions* route_;
};
testing::RouteRegions* UnionMapKthTest::route_ = nullptr;

TEST_F(UnionMapKthTest, UnionIsValidAndFollowsTheBuilding) {
  ASSERT_EQ(route_->regions.size(), 200u);
  UnionMap map;
  for (const auto& r : route_->regions) ASSERT_EQ(map.Add(r, 1), AddStatus::kAdded);
  const auto t0 = std::chrono::steady_clock::now();
  const double area = map.ExploredArea();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto& explored = map.Explored();
  ASSERT_FALSE(explored.empty());
  for (const auto& p : explored) {
    EXPECT_TRUE(geometry::IsSimple(p.outer));
    for (const auto& h : p.holes) EXPECT_TRUE(geometry::IsSimple(h));
  }
  EXPECT_EQ(map.Stats().unlabelled_pieces, 0u);
  // Inside the free space, up to the laser noise along the walls seen.
  const auto free_space = world::FreeSpace(route_->world);
  double full_length = 0.0;
  for (const auto& s : map.FullEdges()) full_length += s.Length();
  const double outside = geometry::Area(geometry::Difference(explored, free_space));
  EXPECT_LT(outside, 0.02 * full_length) << "full edges " << full_length << " m";
  EXPECT_LE(area, geometry::Area(free_space) + 0.02 * full_length);
  // Size: a few times the world's vertices within sensor range of the route.
  std::size_t world_vertices = 0;
  for (const auto& o : route_->world.obstacles)
    for (const auto& v : o.outer) {
      bool near = false;
      for (const auto& q : route_->poses) near = near || (q.Translation() - v).norm() < 8.0;
      world_vertices += near;
    }
  EXPECT_LT(map.Stats().vertices, 3 * world_vertices);
  std::printf("[ metrics  ] 200 regions batch: %.1f ms (join %.1f, label %.1f, clean %.1f, "
              "rebuild %.1f), exact vertices %zu, cleaned %zu, world vertices in view %zu, "
              "area %.1f m2, free edges %zu\n",
              ms, map.Stats().join_ms, map.Stats().label_ms, map.Stats().clean_ms,
              map.Stats().rebuild_ms, map.Stats().last_exact_vertices, map.Stats().vertices,
              world_vertices, area, map.FreeEdges().size());
}

TEST_F(UnionMapKthTest, FullEdgesLieOnWallsAndFreeEdgesOnTheSeenBorder) {
  UnionMap map;
  for (const auto& r : route_->regions) map.Add(r, 3);
  const auto walls = route_->world.Segments();
  std::size_t samples = 0, far = 0;
  double sum = 0.0;
  for (const auto& s : map.FullEdges()) {
    const int n = std::max(1, int(s.Length() / 0.05));
    for (int i = 0; i <= n; ++i) {
      const double d = DistanceToWalls(walls, s.a + (s.b - s.a) * (double(i) / n));
      sum += d;
      far += d > 0.05;
      ++samples;
    }
  }
  ASSERT_GT(samples, 100u);
  EXPECT_LT(double(far), 0.01 * double(samples));
  EXPECT_LT(sum / double(samples), 0.02);
  // A point just outside a free edge is seen by no region, up to the simplification
  // tolerance (1 cm): the edge borders unseen space.
  std::size_t checked = 0, covered = 0;
  for (const auto& e : map.FreeEdges()) {
    EXPECT_GE(e.length_m, map.options().min_free_edge_m);
    EXPECT_EQ(e.robot_id, 3u);
    for (std::size_t i = 0; i + 1 < e.chain.size(); ++i) {
      const geometry::Vec2 d = e.chain[i + 1] - e.chain[i];
      if (d.norm() < 0.1) continue;
      const geometry::Vec2 out = 0.5 * (e.chain[i] + e.chain[i + 1]) +
                                 0.02 * geometry::Vec2(d.y(), -d.x()) / d.norm();
      ++checked;
      for (const auto& r : route_->regions)
        if (geometry::Contains(geometry::ToPolygon(r), out) && Depth(r, out) > 0.02) {
          ++covered;
          break;
        }
    }
  }
  ASSERT_GT(checked, 10u);
  EXPECT_LE(double(covered), 0.01 * double(checked)) << covered << " of " << checked;
}

TEST_F(UnionMapKthTest, OneAtATimeMatchesTheBatch) {
  UnionMap batch, single;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& r : route_->regions) batch.Add(r, 1);
  batch.Flush();
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> ids;
  double free_ms = 0.0;
  for (const auto& r : route_->regions) {
    single.Add(r, 1);
    const auto f0 = std::chrono::steady_clock::now();
    ids.push_back(single.FreeEdges().empty() ? 0 : single.FreeEdges().front().id);
    free_ms = std::max(free_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
  }
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_NEAR(single.ExploredArea(), batch.ExploredArea(), 0.005 * batch.ExploredArea());
  EXPECT_LT(single.Stats().vertices, 2 * batch.Stats().vertices + 50);
  std::printf("[ metrics  ] 200 regions: batch %.0f ms, one at a time %.0f ms (slowest query "
              "%.1f ms), vertices batch %zu / single %zu\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double, std::milli>(t2 - t1).count(), free_ms,
              batch.Stats().vertices, single.Stats().vertices);
}

}  // namespace
}  // namespace fleetmap::map
