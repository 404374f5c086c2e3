#include "central_planner/core/ompl_planner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/segment_inside.hpp"
#include "tests/unit/planner/paths/test_shapes.hpp"

namespace fleetmap::planner {
namespace {

using geometry::MultiPolygon;
using geometry::Vec2;

class OmplPlannerTest : public ::testing::TestWithParam<PathPlannerKind> {};

TEST_P(OmplPlannerTest, PathIsAdmissibleAndNeverShorterThanTheGraph) {
  const MultiPolygon region = ComputeSafeRegion(testing::UCorridor(), {});
  PathPlannerOptions options;
  options.kind = GetParam();
  options.ompl_time_limit_s = 0.5;
  const auto ompl = MakePathPlanner(region, options);
  EXPECT_EQ(ompl->Name(), ToString(GetParam()));
  const auto graph = MakePathPlanner(region);
  const RegionIndex index(region);
  const std::vector<std::pair<Vec2, Vec2>> queries{{{1, 1}, {1, 5}}, {{9, 1}, {2, 5.5}}, {{1, 2}, {9, 2}}};
  for (const auto& [from, to] : queries) {
    const PathResult g = graph->ShortestPath(from, to);
    const PathResult o = ompl->ShortestPath(from, to);
    ASSERT_TRUE(g.ok());
    ASSERT_TRUE(o.ok()) << ompl->Name();
    for (std::size_t i = 0; i + 1 < o.waypoints.size(); ++i)
      EXPECT_TRUE(index.SegmentInside({o.waypoints[i], o.waypoints[i + 1]})) << "segment " << i;
    EXPECT_GE(o.length_m, g.length_m - 1e-9);
    EXPECT_EQ(o.waypoints.front(), from);
    EXPECT_EQ(o.waypoints.back(), to);
  }
}

TEST_P(OmplPlannerTest, StatusesAndNoPath) {
  MultiPolygon region = testing::RectRegion(0, 0, 3, 3);
  region.push_back(geometry::Polygon{testing::Rect(5, 0, 8, 3), {}});
  PathPlannerOptions options;
  options.kind = GetParam();
  options.ompl_time_limit_s = 0.05;
  const auto planner = MakePathPlanner(region, options);
  EXPECT_EQ(planner->ShortestPath({4, 1}, {1, 1}).status, PathStatus::kStartOutside);
  EXPECT_EQ(planner->ShortestPath({1, 1}, {4, 1}).status, PathStatus::kGoalOutside);
  EXPECT_EQ(planner->ShortestPath({1, 1}, {6, 1}).status, PathStatus::kNoPath);
  EXPECT_TRUE(planner->ShortestPath({1, 1}, {2, 2}).ok());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, OmplPlannerTest,
                         ::testing::Values(PathPlannerKind::kOmplRrtConnect, PathPlannerKind::kOmplPrmStar));

TEST(OmplPlannerOptionsTest, BadOptionsThrow) {
  PathPlannerOptions options;
  options.kind = PathPlannerKind::kOmplRrtConnect;
  options.ompl_time_limit_s = 0.0;
  EXPECT_THROW(MakePathPlanner(testing::UCorridor(), options), std::invalid_argument);
  OmplPlannerOptions direct;
  direct.algorithm = PathPlannerKind::kVisibilityGraph;
  EXPECT_THROW(OmplPathPlanner(testing::UCorridor(), direct), std::invalid_argument);
  EXPECT_THROW(OmplPathPlanner({}, OmplPlannerOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
