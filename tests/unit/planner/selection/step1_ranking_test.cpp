// Step1Ranking (candidate_scoring.hpp): the bounded step 1 must hand out exactly the order of
// ranking every candidate, while SELECT_NEW_POS asks for the path lengths of only some. The
// first test checks the full ranking on its own terms; the second compares against it.
#include <gtest/gtest.h>

#include "central_planner/core/candidate_scoring.hpp"
#include "central_planner/core/select_new_pos.hpp"
#include "tests/unit/planner/selection/test_scenes.hpp"

namespace fleetmap::planner {
namespace {

// A 30 m corridor whose paths are up to 4 times their straight line (the fake planner's
// detour), so that the bound and the true score differ; the robot nearer the left end and facing
// it.
testing::SceneData DetourCorridor() {
  return testing::Corridor(30.0, 6.0, 0.3, true, 3.0);
}

const RobotContext kRobot{{8.0, 3.0, 3.0}, 0.2, 1};

SelectOptions ManyCandidates() {
  SelectOptions options;
  options.sampler.samples_per_edge = 60;
  options.sampler.max_draws_per_edge = 240;
  return options;
}

GeometricScoring RankAll(const testing::SceneData& data, const SelectOptions& options,
                         std::uint64_t seed) {
  Rng rng = MakeRng(seed);
  const SceneIndex index = BuildSceneIndex(data.explored, data.full_edges, data.safe_region);
  return ScoreGeometric(data.Scene(), index, kRobot, options.sensor, options.sampler,
                        options.utility, rng);
}

TEST(Step1RankingTest, RankingEverythingScoresEveryCandidateOnItsPathLength) {
  const auto data = DetourCorridor();
  const SelectOptions options = ManyCandidates();
  const GeometricScoring all = RankAll(data, options, 5);
  ASSERT_GT(all.candidates.size(), 60u);
  EXPECT_EQ(all.counts.unscored, 0u);
  EXPECT_EQ(all.counts.scored, all.candidates.size());
  EXPECT_EQ(all.counts.scored + all.counts.unreachable, all.counts.stats.kept);
  for (std::size_t i = 0; i < all.candidates.size(); ++i) {
    const ScoredCandidate& c = all.candidates[i];
    const PathResult path =
        data.planner->ShortestPath(kRobot.pose.Translation(), c.candidate.pose.Translation());
    ASSERT_TRUE(path.ok());
    EXPECT_EQ(c.terms.s, path.length_m) << i;
    EXPECT_EQ(c.log_t_step1, LogUtilityStep1(c.terms, options.utility)) << i;
    if (i > 0) {
      EXPECT_GE(all.candidates[i - 1].log_t_step1, c.log_t_step1) << i;
    }
  }
}

TEST(Step1RankingTest, SelectNewPosGetsTheSameMBestFromFewerPathLengths) {
  const auto data = DetourCorridor();
  const SelectOptions options = ManyCandidates();
  const GeometricScoring all = RankAll(data, options, 5);
  data.planner->length_goals = 0;
  Rng rng = MakeRng(5);
  const SelectResult r = SelectNewPos(data.Scene(), kRobot, options, rng);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.step1_best.size(), options.m_best);
  for (std::size_t i = 0; i < options.m_best; ++i) {
    const ScoredCandidate& lazy = r.step1_best[i];
    const ScoredCandidate& full = all.candidates[i];
    EXPECT_EQ(lazy.candidate.pose.x, full.candidate.pose.x) << i;
    EXPECT_EQ(lazy.candidate.pose.y, full.candidate.pose.y) << i;
    EXPECT_EQ(lazy.log_t_step1, full.log_t_step1) << i;
  }
  EXPECT_EQ(r.valid, all.counts.stats.kept);
  EXPECT_GT(r.unscored, r.valid / 4) << r.reason;  // the far end's candidates need no length
  EXPECT_EQ(static_cast<std::size_t>(data.planner->length_goals), r.valid - r.unscored);
  EXPECT_NE(r.reason.find("ranked out by their bound"), std::string::npos) << r.reason;
}

TEST(Step1RankingTest, UnreachableEverywhereRanksNothing) {
  const auto data = testing::Corridor(10.0, 4.0, 0.3, /*reachable=*/false);
  const SelectOptions options;
  Rng rng = MakeRng(2);
  const SceneIndex index = BuildSceneIndex(data.explored, data.full_edges, data.safe_region);
  Step1Ranking ranking(data.Scene(), index, {{5, 2, 0}, 0, 1}, options.sensor, options.sampler,
                       options.utility, rng);
  EXPECT_EQ(ranking.Next(), nullptr);
  const Step1Counts counts = ranking.Counts();
  EXPECT_GT(counts.stats.kept, 0u);
  EXPECT_EQ(counts.unreachable, counts.stats.kept);
  EXPECT_EQ(counts.scored, 0u);
}

}  // namespace
}  // namespace fleetmap::planner
