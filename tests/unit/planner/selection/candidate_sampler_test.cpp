#include "central_planner/core/candidate_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "tests/unit/planner/selection/test_scenes.hpp"

namespace fleetmap::planner {
namespace {

using testing::Corridor;
using testing::Rect;

double DistanceToChain(const std::vector<geometry::Vec2>& chain, const geometry::Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < chain.size(); ++i) {
    best = std::min(best, geometry::DistanceToSegment(p, {chain[i - 1], chain[i]}));
  }
  return best;
}

TEST(CandidateSamplerTest, SameSeedSameCandidates) {
  const auto data = Corridor();
  Rng a = MakeRng(7);
  Rng b = MakeRng(7);
  Rng c = MakeRng(8);
  const SampleResult ra = SampleCandidates(data.Scene(), {}, {}, a);
  const SampleResult rb = SampleCandidates(data.Scene(), {}, {}, b);
  const SampleResult rc = SampleCandidates(data.Scene(), {}, {}, c);
  ASSERT_FALSE(ra.candidates.empty());
  ASSERT_EQ(ra.candidates.size(), rb.candidates.size());
  for (std::size_t i = 0; i < ra.candidates.size(); ++i) {
    EXPECT_EQ(ra.candidates[i].pose.x, rb.candidates[i].pose.x);
    EXPECT_EQ(ra.candidates[i].pose.y, rb.candidates[i].pose.y);
    EXPECT_EQ(ra.candidates[i].pose.theta, rb.candidates[i].pose.theta);
  }
  EXPECT_NE(ra.candidates.front().pose.x, rc.candidates.front().pose.x);
}

TEST(CandidateSamplerTest, CandidatesAreSafeAwayFromWallsAndSeeTheirEdge) {
  const auto data = Corridor();
  SamplerOptions options;
  // More than the safe region's own clearance (the default), so that it refuses positions.
  options.wall_clearance_m = 0.5;
  SensorModel sensor;
  sensor.max_range_m = 3.0;
  Rng rng = MakeRng(1);
  const SampleResult r = SampleCandidates(data.Scene(), sensor, options, rng);
  EXPECT_EQ(r.candidates.size(), 2 * options.samples_per_edge);
  EXPECT_EQ(r.stats.kept, r.candidates.size());
  EXPECT_EQ(r.stats.drawn, r.stats.kept + r.stats.outside_safe_region + r.stats.near_wall +
                               r.stats.edge_not_visible);
  EXPECT_GT(r.stats.near_wall, 0u);  // the band reaches the walls at the corridor's corners
  for (const Candidate& c : r.candidates) {
    const geometry::Vec2 p = c.pose.Translation();
    EXPECT_TRUE(geometry::Contains(data.safe_region, p));
    for (const geometry::Segment& wall : data.full_edges) {
      EXPECT_GE(geometry::DistanceToSegment(p, wall), options.wall_clearance_m - 1e-12);
    }
    const auto& edge = data.free_edges[c.edge_index];
    EXPECT_EQ(c.edge_id, edge.id);
    const double band = DistanceToChain(edge.chain, p);
    EXPECT_GE(band, options.band_min_m - 1e-9);
    EXPECT_LE(band, options.band_max_m + 1e-9);
    EXPECT_LT(DistanceToChain(edge.chain, c.target), 1e-9);
    EXPECT_LE((c.target - p).norm(), sensor.max_range_m);
    const geometry::Vec2 d = c.target - p;
    EXPECT_NEAR(geometry::NormalizeAngle(std::atan2(d.y(), d.x()) - c.pose.theta), 0.0, 1e-12);
  }
}

// A room [0, 6]^2 whose east wall has a 0.2 m gap at y = 3; through it the robot saw a thin
// wedge out to x = 9, whose far end is the free edge. The band (0.3-2 m) lies inside the wedge,
// outside C_r- (the room eroded by 0.3 m): no position. The far band (2-5 m) reaches back
// through the gap into the room, where positions see the edge along the wedge.
TEST(CandidateSamplerTest, AnEdgeAtTheEndOfAThinWedgeGetsPositionsFromTheFarBand) {
  testing::SceneData d;
  const geometry::Ring outline = {{0, 0}, {6, 0},   {6, 2.9}, {9, 2.8},
                                  {9, 3.2}, {6, 3.1}, {6, 6},   {0, 6}};
  d.explored = {geometry::Polygon{outline, {}}};
  map::FreeEdge edge;
  edge.id = 7;
  edge.chain = {{9, 2.8}, {9, 3.2}};
  edge.length_m = 0.4;
  d.free_edges = {edge};
  d.full_edges = {{{0, 0}, {6, 0}}, {{6, 0}, {6, 2.9}}, {{6, 3.1}, {6, 6}},
                  {{6, 6}, {0, 6}}, {{0, 6}, {0, 0}}};
  d.safe_region = {geometry::Polygon{Rect(0.3, 0.3, 5.7, 5.7), {}}};
  d.planner = std::make_unique<testing::StraightLinePlanner>(d.safe_region);
  SamplerOptions near_only;
  near_only.far_band_max_m = 0.0;
  Rng a = MakeRng(3);
  const SampleResult none = SampleCandidates(d.Scene(), {}, near_only, a);
  EXPECT_TRUE(none.candidates.empty());
  EXPECT_EQ(none.stats.drawn, near_only.max_draws_per_edge);
  const SamplerOptions options;
  Rng b = MakeRng(3);
  const SampleResult far = SampleCandidates(d.Scene(), {}, options, b);
  ASSERT_FALSE(far.candidates.empty());
  for (const Candidate& c : far.candidates) {
    const geometry::Vec2 p = c.pose.Translation();
    EXPECT_TRUE(geometry::Contains(d.safe_region, p));
    const double band = DistanceToChain(edge.chain, p);
    EXPECT_GE(band, options.band_max_m - 1e-9);
    EXPECT_LE(band, options.far_band_max_m + 1e-9);
    EXPECT_LT(DistanceToChain(edge.chain, c.target), 1e-9);
  }
}

TEST(CandidateSamplerTest, OutOfRangeEdgesAreNotVisible) {
  const auto data = Corridor();
  SamplerOptions options;
  options.band_min_m = 0.5;
  SensorModel sensor;
  sensor.max_range_m = 0.3;  // closer than the band
  Rng rng = MakeRng(3);
  const SampleResult r = SampleCandidates(data.Scene(), sensor, options, rng);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_GT(r.stats.edge_not_visible, 0u);
}

TEST(CandidateSamplerTest, AnObstacleHidesTheEdge) {
  auto data = Corridor();
  // A pillar in front of the right end, inside the sampling band.
  const geometry::Ring pillar{{8.9, 3.5}, {9.4, 3.5}, {9.4, 0.5}, {8.9, 0.5}};  // clockwise
  data.explored[0].holes = {pillar};
  Rng rng = MakeRng(5);
  SamplerOptions options;
  options.max_draws_per_edge = 200;
  options.samples_per_edge = 200;
  const SampleResult r = SampleCandidates(data.Scene(), {}, options, rng);
  EXPECT_GT(r.stats.edge_not_visible, 0u);
  for (const Candidate& c : r.candidates) {
    for (std::size_t i = 0; i < pillar.size(); ++i) {
      EXPECT_FALSE(
          geometry::SegmentsIntersect({c.pose.Translation(), c.target}, geometry::Edge(pillar, i)));
    }
  }
}

TEST(CandidateSamplerTest, NothingOutsideTheSafeRegion) {
  auto data = Corridor();
  data.safe_region.clear();
  Rng rng = MakeRng(2);
  const SampleResult r = SampleCandidates(data.Scene(), {}, {}, rng);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.stats.outside_safe_region, r.stats.drawn);
}

TEST(CandidateSamplerTest, BadOptionsThrow) {
  const auto data = Corridor();
  Rng rng = MakeRng(2);
  SamplerOptions bad;
  bad.band_max_m = 0.1;
  bad.band_min_m = 0.5;
  EXPECT_THROW(SampleCandidates(data.Scene(), {}, bad, rng), std::invalid_argument);
  bad = SamplerOptions{};
  bad.far_band_max_m = -1.0;
  EXPECT_THROW(SampleCandidates(data.Scene(), {}, bad, rng), std::invalid_argument);
  bad = SamplerOptions{};
  bad.max_draws_per_edge = 1;
  EXPECT_THROW(SampleCandidates(data.Scene(), {}, bad, rng), std::invalid_argument);
  SensorModel blind;
  blind.max_range_m = 0.0;
  EXPECT_THROW(SampleCandidates(data.Scene(), blind, {}, rng), std::invalid_argument);
  const SceneIndex index = BuildSceneIndex(data.explored, data.full_edges, data.safe_region);
  SampleResult out;
  EXPECT_THROW(SampleNearFreeEdge(data.Scene(), index, 9, {}, {}, rng, out), std::invalid_argument);
}

}  // namespace
}  // namespace fleetmap::planner
