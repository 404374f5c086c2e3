#include "central_planner/core/visibility_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "tests/unit/planner/paths/test_shapes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::MultiPolygon;
using geometry::Vec2;

TEST(VisibilityGraphTest, UCorridorPathGoesAroundTheWall) {
  const MultiPolygon region = testing::UCorridor();
  const auto planner = MakePathPlanner(region);
  EXPECT_EQ(planner->Name(), "visibility_graph");
  const Vec2 start(1, 1), goal(1, 5);
  const PathResult r = planner->ShortestPath(start, goal);
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  // Around the wall's two corners (8, 2.8) and (8, 3.2), along the wall's end edge.
  const double expected = (Vec2(8, 2.8) - start).norm() + 0.4 + (goal - Vec2(8, 3.2)).norm();
  EXPECT_NEAR(r.length_m, expected, 0.01);
  EXPECT_TRUE(IsAdmissible(region, r.waypoints));
  ASSERT_GE(r.waypoints.size(), 4u);
  EXPECT_EQ(r.waypoints.front(), start);
  EXPECT_EQ(r.waypoints.back(), goal);
  const std::vector<double> lengths = planner->PathLengths(start, {goal, Vec2(9, 1), Vec2(9, 5)});
  ASSERT_EQ(lengths.size(), 3u);
  EXPECT_NEAR(lengths[0], r.length_m, 1e-9);
  EXPECT_NEAR(lengths[1], 8.0, 1e-9);
  EXPECT_NEAR(lengths[2], (Vec2(8, 2.8) - start).norm() + (Vec2(9, 5) - Vec2(8, 2.8)).norm(), 1e-9);
}

TEST(VisibilityGraphTest, MatchesTheAnalyticDetourAroundAHole) {
  const MultiPolygon region = testing::SquareWithHole();
  VisibilityGraphPlanner planner(region);
  EXPECT_EQ(planner.NodeCount(), 4u);  // the hole's corners; the outer square has no reflex vertex
  const PathResult r = planner.ShortestPath({5, 1}, {5, 9});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.length_m, 2 * std::hypot(1.0, 3.0) + 2.0, 1e-9);
  EXPECT_TRUE(IsAdmissible(region, r.waypoints));
}

TEST(VisibilityGraphTest, StartOrGoalOutside) {
  const auto planner = MakePathPlanner(testing::UCorridor());
  EXPECT_EQ(planner->ShortestPath({-1, 1}, {1, 5}).status, PathStatus::kStartOutside);
  EXPECT_EQ(planner->ShortestPath({1, 1}, {4, 3}).status, PathStatus::kGoalOutside);  // in the wall
  EXPECT_TRUE(std::isinf(planner->PathLengths({1, 1}, {{4, 3}})[0]));
  EXPECT_STREQ(ToString(PathStatus::kGoalOutside), "goal_outside");
}

TEST(VisibilityGraphTest, DisconnectedComponentsHaveNoPath) {
  MultiPolygon region = testing::RectRegion(0, 0, 3, 3);
  region.push_back(geometry::Polygon{testing::Rect(5, 0, 8, 3), {}});
  const auto planner = MakePathPlanner(region);
  const PathResult r = planner->ShortestPath({1, 1}, {6, 1});
  EXPECT_EQ(r.status, PathStatus::kNoPath);
  EXPECT_TRUE(r.waypoints.empty());
  const std::vector<double> lengths = planner->PathLengths({1, 1}, {{6, 1}, {2, 2}});
  EXPECT_TRUE(std::isinf(lengths[0]));
  EXPECT_NEAR(lengths[1], std::sqrt(2.0), 1e-12);
}

TEST(VisibilityGraphTest, PathAlongABoundaryEdgeIsAdmissible) {
  const MultiPolygon region = testing::UCorridor();
  const auto planner = MakePathPlanner(region);
  // Both ends on the wall's lower face: the straight path runs along the boundary edge.
  const PathResult along = planner->ShortestPath({1, 2.8}, {7, 2.8});
  ASSERT_TRUE(along.ok());
  EXPECT_EQ(along.waypoints.size(), 2u);
  EXPECT_NEAR(along.length_m, 6.0, 1e-12);
  EXPECT_TRUE(IsAdmissible(region, along.waypoints));
  // From the lower face to the upper face: around the wall's end, along its end edge.
  const PathResult around = planner->ShortestPath({7, 2.8}, {7, 3.2});
  ASSERT_TRUE(around.ok());
  EXPECT_NEAR(around.length_m, 2.4, 1e-9);
  EXPECT_TRUE(IsAdmissible(region, around.waypoints));
}

TEST(VisibilityGraphTest, SimplifiedNodesStillGiveAdmissiblePaths) {
  const MultiPolygon region = ComputeSafeRegion(testing::UCorridor(), {});
  VisibilityGraphOptions options;
  options.simplify_above_vertices = 0;  // force the simplified node set
  VisibilityGraphPlanner simplified(region, options);
  VisibilityGraphPlanner exact(region);
  const PathResult a = simplified.ShortestPath({1, 1}, {1, 5});
  const PathResult b = exact.ShortestPath({1, 1}, {1, 5});
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(IsAdmissible(region, a.waypoints));
  EXPECT_GE(a.length_m, b.length_m - 1e-9);
  EXPECT_LT(a.length_m, b.length_m + 0.2);
}

// A grid of goals over two rooms (one with a hole, one unreachable): PathLengths must give
// ShortestPath's length everywhere and infinity where there is no path.
TEST(VisibilityGraphTest, PathLengthsMatchesShortestPathOnAGrid) {
  MultiPolygon region = testing::SquareWithHole();
  region.push_back(geometry::Polygon{testing::Rect(12, 0, 15, 3), {}});
  const VisibilityGraphPlanner planner(region);
  std::vector<Vec2> goals;
  for (double x = 0.25; x < 15.0; x += 0.5)
    for (double y = 0.25; y < 10.0; y += 0.5) goals.emplace_back(x, y);
  for (const Vec2& start : {Vec2(5, 1), Vec2(1, 9), Vec2(13, 1)}) {
    const std::vector<double> lengths = planner.PathLengths(start, goals);
    ASSERT_EQ(lengths.size(), goals.size());
    int found = 0;
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const PathResult r = planner.ShortestPath(start, goals[g]);
      if (r.ok()) {
        ++found;
        EXPECT_NEAR(lengths[g], r.length_m, 1e-9) << goals[g].transpose();
      } else {
        EXPECT_TRUE(std::isinf(lengths[g])) << goals[g].transpose();
      }
    }
    EXPECT_GT(found, 30);
  }
  EXPECT_TRUE(planner.PathLengths({5, 1}, {}).empty());
  EXPECT_TRUE(std::isinf(planner.PathLengths({5, 5}, {{5, 1}})[0]));  // start in the hole
}

TEST(VisibilityGraphTest, BadInputThrows) {
  EXPECT_THROW(MakePathPlanner({}), std::invalid_argument);
  PathPlannerOptions options;
  options.simplify_tolerance_m = -1.0;
  EXPECT_THROW(MakePathPlanner(testing::UCorridor(), options), std::invalid_argument);
  EXPECT_THROW(MakePathPlanner({geometry::Polygon{{{0, 0}, {1, 1}}, {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
