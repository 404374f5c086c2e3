#include "central_planner/core/select_new_pos.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <stdexcept>

#include "tests/unit/planner/selection/test_scenes.hpp"

namespace fleetmap::planner {
namespace {

using testing::Corridor;

bool PathInside(const geometry::MultiPolygon& region, const std::vector<geometry::Vec2>& path) {
  for (const geometry::Vec2& p : path) {
    if (!geometry::Contains(region, p)) return false;
  }
  return true;
}

TEST(SelectNewPosTest, PicksTheObviouslyBestFreeEdge) {
  const auto data = Corridor();
  const RobotContext robot{{7.0, 2.0, 0.0}, 0.1, 1};
  Rng rng = MakeRng(11);
  const SelectOptions options;
  const SelectResult r = SelectNewPos(data.Scene(), robot, options, rng);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.sampled_edge_id, 2u);  // the right end, 3 m away, not the left one 7 m away
  EXPECT_EQ(r.free_edge_id, 2u);
  EXPECT_GT(r.pose.x, 7.0);
  EXPECT_EQ(data.planner->length_queries, 1);  // step 1 asks for path lengths from one start
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_TRUE(r.path.front().isApprox(robot.pose.Translation()));
  EXPECT_TRUE(r.path.back().isApprox(r.pose.Translation()));
  EXPECT_TRUE(PathInside(data.safe_region, r.path));
  EXPECT_NEAR(r.terms.s, (r.pose.Translation() - robot.pose.Translation()).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(r.terms.gamma, robot.gamma);
  EXPECT_EQ(r.terms.n_e, 2u);  // the end points of the right free edge
  EXPECT_NEAR(r.log_t, LogUtility(r.terms, options.utility), 1e-12);
  EXPECT_GE(r.sampled, r.valid);
  EXPECT_GE(r.valid, r.scored);
  EXPECT_GT(r.scored, 0u);
  ASSERT_EQ(r.step1_best.size(), options.m_best);
  for (std::size_t i = 1; i < r.step1_best.size(); ++i) {
    EXPECT_GE(r.step1_best[i - 1].log_t_step1, r.step1_best[i].log_t_step1);
  }
}

TEST(SelectNewPosTest, SameSeedSameSelection) {
  const auto data = Corridor();
  const RobotContext robot{{3.0, 1.0, 1.0}, 0.0, 1};
  Rng a = MakeRng(4);
  Rng b = MakeRng(4);
  const SelectResult ra = SelectNewPos(data.Scene(), robot, {}, a);
  const SelectResult rb = SelectNewPos(data.Scene(), robot, {}, b);
  ASSERT_TRUE(ra.ok());
  EXPECT_EQ(ra.pose.x, rb.pose.x);
  EXPECT_EQ(ra.pose.y, rb.pose.y);
  EXPECT_EQ(ra.pose.theta, rb.pose.theta);
  EXPECT_EQ(ra.log_t, rb.log_t);
}

TEST(SelectNewPosTest, NoFreeEdgeLeft) {
  auto data = Corridor();
  data.free_edges.clear();
  Rng rng = MakeRng(1);
  const SelectResult r = SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, {}, rng);
  EXPECT_EQ(r.status, SelectStatus::kNoFreeEdge);
  EXPECT_FALSE(r.reason.empty());
}

TEST(SelectNewPosTest, NoValidCandidateSaysWhy) {
  const auto data = Corridor(10.0, 1.0);  // 1 m wide: every sample is near a wall
  SelectOptions options;
  options.sampler.wall_clearance_m = 0.6;
  Rng rng = MakeRng(1);
  const SelectResult r = SelectNewPos(data.Scene(), {{5, 0.5, 0}, 0, 1}, options, rng);
  EXPECT_EQ(r.status, SelectStatus::kNoValidCandidate);
  EXPECT_NE(r.reason.find("too close to a full edge"), std::string::npos) << r.reason;
  EXPECT_GT(r.sampled, 0u);
  EXPECT_EQ(r.valid, 0u);
  EXPECT_STREQ(ToString(r.status), "no_valid_candidate");
}

TEST(SelectNewPosTest, NoAdmissiblePath) {
  const auto data = Corridor(10.0, 4.0, 0.3, /*reachable=*/false);
  Rng rng = MakeRng(1);
  const SelectResult r = SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, {}, rng);
  EXPECT_EQ(r.status, SelectStatus::kNoAdmissiblePath);
  EXPECT_GT(r.valid, 0u);
  EXPECT_EQ(r.scored, 0u);
}

// The robot stands slightly nearer the right end: step 1 prefers it; a landmark seen only
// from the left end wins step 2. Corners are given no weight so that the landmark counts.
SelectOptions RerankOptions() {
  SelectOptions options;
  options.sampler.band_min_m = 0.3;
  options.sampler.band_max_m = 0.35;
  options.sampler.samples_per_edge = 40;
  options.sampler.max_draws_per_edge = 160;
  options.m_best = 80;
  options.utility.scale_n_e = 0.0;
  return options;
}

// RerankOptions in glimpse mode with the m best, and the robot in the corridor both use.
SelectOptions GlimpseOptions(std::size_t m_best) {
  SelectOptions options = RerankOptions();
  options.mode = PerceptionMode::kGlimpse;
  options.m_best = m_best;
  return options;
}
const RobotContext kCorridorRobot{{5.15, 2.0, std::numbers::pi / 2}, 0.0, 1};

TEST(SelectNewPosTest, PredictedLandmarksReRankInStep2) {
  auto data = Corridor();
  data.landmarks = {{7, "poster", 0.9, {1.0, 0.0}}};
  const RobotContext robot{{5.15, 2.0, std::numbers::pi / 2}, 0.0, 1};
  for (std::uint64_t seed = 21; seed < 26; ++seed) {
    Rng rng = MakeRng(seed);
    const SelectResult r = SelectNewPos(data.Scene(), robot, RerankOptions(), rng);
    ASSERT_TRUE(r.ok()) << r.reason;
    ASSERT_FALSE(r.step1_best.empty());
    EXPECT_EQ(r.step1_best.front().candidate.edge_id, 2u) << seed;  // step 1: the nearer end
    EXPECT_EQ(r.sampled_edge_id, 1u) << seed;                       // step 2: the landmark's
    ASSERT_EQ(r.terms.p.size(), 1u);
    EXPECT_DOUBLE_EQ(r.terms.p[0], 0.9);
    EXPECT_LT(LogUtilityStep1(r.terms, RerankOptions().utility), r.step1_best.front().log_t_step1);
  }
  // Without the landmark the nearer end keeps its step-1 lead.
  data.landmarks.clear();
  Rng rng = MakeRng(21);
  EXPECT_EQ(SelectNewPos(data.Scene(), robot, RerankOptions(), rng).sampled_edge_id, 2u);
}

TEST(SelectNewPosTest, GlimpsesReRankInStep2AndTheirCostIsCounted) {
  const auto data = Corridor();
  const RobotContext& robot = kCorridorRobot;
  const SelectOptions options = GlimpseOptions(60);
  geometry::Vec2 at = robot.pose.Translation();
  int calls = 0;
  const GlimpseFn glimpse = [&](const geometry::Pose2& pose) {
    ++calls;
    GlimpseResult g;
    g.travelled_m = (pose.Translation() - at).norm();
    at = pose.Translation();
    if (pose.x < 5.0) g.p = {0.95};
    return g;
  };
  Rng rng = MakeRng(21);
  const SelectResult r = SelectNewPos(data.Scene(), robot, options, rng, glimpse);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(static_cast<std::size_t>(calls), r.step1_best.size());
  EXPECT_EQ(r.step1_best.front().candidate.edge_id, 2u);
  EXPECT_EQ(r.sampled_edge_id, 1u);
  EXPECT_GT(r.glimpse_distance_m, 4.0);
}

TEST(SelectNewPosTest, GlimpsesAreVisitedAsANearestNeighbourTour) {
  const auto data = Corridor();
  const RobotContext& robot = kCorridorRobot;
  const SelectOptions options = GlimpseOptions(8);
  std::vector<geometry::Vec2> visited;
  const GlimpseFn glimpse = [&](const geometry::Pose2& pose) {
    visited.push_back(pose.Translation());
    return GlimpseResult{};
  };
  Rng rng = MakeRng(21);
  const SelectResult r = SelectNewPos(data.Scene(), robot, options, rng, glimpse);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(visited.size(), r.step1_best.size());
  ASSERT_GE(visited.size(), 3u);
  // Every candidate once, each the nearest of those left to where the last glimpse stood.
  std::vector<geometry::Vec2> left;
  for (const ScoredCandidate& c : r.step1_best) left.push_back(c.candidate.pose.Translation());
  geometry::Vec2 at = robot.pose.Translation();
  double tour = 0.0;
  for (const geometry::Vec2& v : visited) {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t index = left.size();
    for (std::size_t i = 0; i < left.size(); ++i)
      if ((left[i] - at).norm() < nearest) {
        nearest = (left[i] - at).norm();
        index = i;
      }
    ASSERT_LT(index, left.size());
    EXPECT_NEAR((v - at).norm(), nearest, 1e-9);
    left.erase(left.begin() + long(index));
    tour += (v - at).norm();
    at = v;
  }
  EXPECT_TRUE(left.empty());
  // Shorter than visiting them in the ranking's order.
  double ranked = 0.0;
  at = robot.pose.Translation();
  for (const ScoredCandidate& c : r.step1_best) {
    ranked += (c.candidate.pose.Translation() - at).norm();
    at = c.candidate.pose.Translation();
  }
  EXPECT_LE(tour, ranked);
}

TEST(SelectNewPosTest, UnreachedGlimpsesAreNoValidCandidate) {
  const auto data = Corridor();
  SelectOptions options;
  options.mode = PerceptionMode::kGlimpse;
  const GlimpseFn never = [](const geometry::Pose2&) {
    GlimpseResult g;
    g.reached = false;
    return g;
  };
  Rng rng = MakeRng(2);
  const SelectResult r = SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, options, rng, never);
  EXPECT_EQ(r.status, SelectStatus::kNoValidCandidate);
}

TEST(SelectNewPosTest, BadInputThrows) {
  const auto data = Corridor();
  Rng rng = MakeRng(2);
  SelectOptions glimpse_without_callback;
  glimpse_without_callback.mode = PerceptionMode::kGlimpse;
  EXPECT_THROW(SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, glimpse_without_callback, rng),
               std::invalid_argument);
  SelectOptions no_m;
  no_m.m_best = 0;
  EXPECT_THROW(SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, no_m, rng), std::invalid_argument);
  EXPECT_THROW(SelectNewPos(data.Scene(), {{5, 2, 0}, -1.0, 1}, {}, rng), std::invalid_argument);
  // d_l searched less far than f_min's threshold would make f_min wrong beyond the search.
  SelectOptions short_d_l;
  short_d_l.sampler.d_l_search_m = 0.5 * short_d_l.utility.f_min_threshold_m;
  EXPECT_THROW(SelectNewPos(data.Scene(), {{5, 2, 0}, 0, 1}, short_d_l, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
