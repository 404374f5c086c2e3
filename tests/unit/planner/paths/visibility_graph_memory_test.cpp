// The incremental visibility graph (visibility_graph_memory.hpp) gives the graph a rebuild from
// scratch gives, on a sequence of safe regions grown the way exploration grows them (discs of
// sensor range around a walk through KTH floor 50041193, Aydemir et al., IROS 2012, shipped in
// config/worlds/kth/), with some regions cut back as a pose correction may do, and on small
// shapes where the graph changes in known ways.
#include "central_planner/core/visibility_graph_memory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/visibility_graph.hpp"
#include "shared/common/rng.hpp"
#include "shared/geometry/polygon_ops.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"
#include "tests/unit/planner/paths/test_shapes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::MultiPolygon;
using geometry::Vec2;

constexpr double kRadius = 0.25;

MultiPolygon Disc(const Vec2& c, double r) {
  geometry::Ring ring;
  for (int k = 0; k < 80; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 40.0;
    ring.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return {geometry::Polygon{ring, {}}};
}

// Builds the graph of `safe` from scratch and with `memory`, and expects the same edges.
void ExpectSameGraph(const MultiPolygon& safe, VisibilityGraphMemory& memory,
                     const std::string& what) {
  const VisibilityGraphPlanner scratch(safe);
  const VisibilityGraphPlanner incremental(safe, {}, &memory);
  ASSERT_EQ(incremental.NodeCount(), scratch.NodeCount()) << what;
  EXPECT_EQ(incremental.EdgePairs(), scratch.EdgePairs()) << what;
  EXPECT_EQ(incremental.EdgeCount(), scratch.EdgeCount()) << what;
}

TEST(VisibilityGraphMemoryTest, AGrowingAndShrinkingRegionGivesTheGraphOfARebuild) {
  const world::World w =
      world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/50041193.world");
  const auto starts = world::PickStartPoses(w, 1, kRadius, 3);
  ASSERT_EQ(starts.size(), 1u);
  const MultiPolygon free_space = world::ReachableFreeSpace(w, starts, kRadius);
  const RegionIndex free_index(free_space);
  Rng rng = MakeRng(7);
  std::normal_distribution<double> step(0.0, 3.0);
  Vec2 here = starts.front().Translation();
  MultiPolygon explored;
  VisibilityGraphMemory memory;
  std::size_t kept = 0, tested = 0, scratch_pairs = 0;
  for (int k = 0; k < 80; ++k) {
    for (int tries = 0; tries < 50; ++tries) {  // a random step that stays in free space
      const Vec2 next = here + Vec2(step(rng), step(rng));
      if (free_index.SegmentInside({here, next})) {
        here = next;
        break;
      }
    }
    explored = geometry::Union(explored, geometry::Intersection(free_space, Disc(here, 8.0)));
    // Every seventh step a pose correction cuts a piece back out of the map.
    if (k % 7 == 6) explored = geometry::Difference(explored, Disc(here + Vec2(2.0, 0.0), 1.5));
    const MultiPolygon safe = ComputeSafeRegion(explored, SafeRegionOptions{});
    if (safe.empty()) continue;
    ExpectSameGraph(safe, memory, "step " + std::to_string(k));
    const VisibilityGraphMemory::Stats& s = memory.LastStats();
    kept += s.kept_pairs;
    tested += s.tested_pairs;
    const std::size_t n = s.nodes;
    scratch_pairs += n * (n - 1) / 2;
  }
  // The memory pays off: most visible pairs are taken over, and far fewer pairs are tested
  // than the node pairs a rebuild looks at.
  EXPECT_GT(kept, 0u);
  EXPECT_LT(tested * 4, scratch_pairs);
}

TEST(VisibilityGraphMemoryTest, ADoorThatOpensAndClosesGivesTheGraphOfARebuild) {
  VisibilityGraphMemory memory;
  const MultiPolygon closed = testing::UCorridor();
  // The same room with a door in the wall at x in [3, 4].
  const MultiPolygon open = geometry::Union(closed, testing::RectRegion(3, 2.7, 4, 3.3));
  ExpectSameGraph(closed, memory, "closed");
  ExpectSameGraph(open, memory, "open");
  EXPECT_GT(memory.LastStats().changed_edges, 0u);
  // The door's four corners, and the wall end's two whose ring neighbours moved.
  EXPECT_EQ(memory.LastStats().new_nodes, 6u);
  ExpectSameGraph(closed, memory, "closed again");
  ExpectSameGraph(closed, memory, "unchanged");
  EXPECT_EQ(memory.LastStats().changed_edges, 0u);
  EXPECT_EQ(memory.LastStats().new_nodes, 0u);
  EXPECT_EQ(memory.LastStats().tested_pairs, 0u);
  // A region with nothing in common, then the first one again.
  ExpectSameGraph(testing::SquareWithHole(), memory, "other");
  ExpectSameGraph(open, memory, "open again");
}

TEST(VisibilityGraphMemoryTest, PathsMatchTheRebuiltPlanner) {
  VisibilityGraphMemory memory;
  const MultiPolygon closed = testing::UCorridor();
  const MultiPolygon open = geometry::Union(closed, testing::RectRegion(3, 2.7, 4, 3.3));
  (void)MakePathPlanner(closed, {}, &memory);
  const auto incremental = MakePathPlanner(open, {}, &memory);
  const auto scratch = MakePathPlanner(open);
  const PathResult a = incremental->ShortestPath({1, 1}, {1, 5});
  const PathResult b = scratch->ShortestPath({1, 1}, {1, 5});
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_LT(a.length_m, 6.0);  // through the door, not around the wall's end
}

}  // namespace
}  // namespace fleetmap::planner
