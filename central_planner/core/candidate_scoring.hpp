#pragma once
// Step 1 of the paper's two-step evaluation (section 3), shared by SELECT_NEW_POS and the
// baseline strategies: sample the candidates (RDN_SAMPLE), get admissible path lengths s from
// the robot through one PathPlanner::LengthsFrom query (for SELECT_NEW_POS only those of the
// candidates that can still be among the m best, Step1Ranking), and fill the terms of
// equation 1 known from where the robot stands: s, s_v and l_v of the closest free edge, the
// rotation theta, the robot's Gamma and d_l. Then, for the few that go on, the admissible
// path itself.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "central_planner/core/candidate_sampler.hpp"
#include "central_planner/core/utility.hpp"

namespace fleetmap::planner {

// One candidate with its terms and scores.
struct ScoredCandidate {
  Candidate candidate;
  UtilityTerms terms;
  std::uint64_t closest_edge_id = 0;  // the free edge whose s_v and l_v are in terms
  double log_t_step1 = -std::numeric_limits<double>::infinity();
  // What the selection maximises: log T with the perceptual terms (paper) or a baseline's score.
  double score = -std::numeric_limits<double>::infinity();
  std::vector<geometry::Vec2> path;  // the admissible path from the robot, once attached
};

// What step 1 did with the draws: RDN_SAMPLE's counts, then the path lengths.
struct Step1Counts {
  SampleStats stats;
  std::size_t scored = 0;       // given an admissible path length, and reachable
  std::size_t unreachable = 0;  // given a path length: none (no admissible path)
  std::size_t unscored = 0;     // never given a path length: ranked out by their bound
};

struct GeometricScoring {
  // The reachable candidates (finite s), best log_t_step1 first; ties keep sampling order.
  std::vector<ScoredCandidate> candidates;
  Step1Counts counts;  // unscored is 0: every valid candidate was given a path length
};

// The closest free edge to a point: its index in the scene's list and the distance.
struct ClosestEdge {
  std::size_t index = 0;
  double distance_m = 0.0;
};

// The closest free edge (with at least 2 points) to p, for the s_v term of every candidate: a
// grid over the edges' segments, searched in growing squares around p, exact (the nearest
// segment wins, ties go to the lower edge index); nullopt when no edge has 2 points.
class FreeEdgeIndex {
 public:
  explicit FreeEdgeIndex(const std::vector<map::FreeEdge>& edges);
  std::optional<ClosestEdge> Closest(const geometry::Vec2& p) const;

 private:
  std::optional<SegmentIndex> segments_;  // none when no edge has 2 points
  std::vector<std::size_t> owner_;        // segment -> edge index
};

// The heading the robot should have on arrival: facing the target for a limited field of
// view; none (arrive as the path leads) for an omnidirectional sensor.
std::optional<double> GoalHeading(const SensorModel& sensor, const Candidate& candidate);

// Step 1's ranking, produced candidate by candidate, so that SELECT_NEW_POS computes path
// lengths only for the candidates that can still be among its m best. Step 1's log T falls as
// s grows (every scale is >= 0), and s is never shorter than the straight line from the robot;
// so each candidate's score with the straight-line length is a bound on its true score. Path
// lengths are computed in decreasing order of that bound, and a candidate is handed out once
// no candidate without a length could still come before it. The order is exactly that of
// ranking every candidate (best log_t_step1 first, ties in sampling order).
class Step1Ranking {
 public:
  // Samples the candidates (RDN_SAMPLE, drawing from `rng`) and bounds their scores; the
  // scene must outlive the ranking. Throws std::invalid_argument on bad options or Gamma.
  Step1Ranking(const SelectionScene& scene, const SceneIndex& index, const RobotContext& robot,
               const SensorModel& sensor, const SamplerOptions& sampler,
               const UtilityOptions& utility, Rng& rng);
  // The next reachable candidate of the ranking, with its path length; nullptr when none is
  // left. The pointer stays valid while the ranking lives.
  const ScoredCandidate* Next();
  Step1Counts Counts() const;

 private:
  bool Precedes(std::size_t a, double score_a, std::size_t b, double score_b) const;
  bool ScoredAfter(std::size_t a, std::size_t b) const;  // heap order of scored_
  void Score(std::size_t i);

  const SelectionScene& scene_;
  UtilityOptions utility_;
  geometry::Vec2 from_;
  std::vector<ScoredCandidate> all_;  // every valid candidate, in sampling order
  std::vector<double> bound_;         // its bound on log_t_step1
  std::vector<std::size_t> by_bound_; // candidates by decreasing bound, ties in sampling order
  std::size_t next_unscored_ = 0;     // position in by_bound_
  std::vector<std::size_t> scored_;   // reachable, not handed out yet: a heap, best on top
  std::unique_ptr<PathLengthQuery> lengths_;  // made on the first Next
  Step1Counts counts_;  // unscored is derived (Counts)
};

// Samples and ranks every candidate of step 1 (for the baselines, which score all of them).
// Throws std::invalid_argument on bad options.
GeometricScoring ScoreGeometric(const SelectionScene& scene, const SceneIndex& index,
                                const RobotContext& robot, const SensorModel& sensor,
                                const SamplerOptions& sampler, const UtilityOptions& utility,
                                Rng& rng);

// Plans the admissible path to the candidate (PathPlanner::ShortestPath); on success stores
// it, sets s to its length and theta to the turning along it (utility.hpp PathRotation), sets
// the arrival heading for an omnidirectional sensor, recomputes log_t_step1 (not score) and
// returns true.
bool AttachPath(const SelectionScene& scene, const RobotContext& robot, const SensorModel& sensor,
                const UtilityOptions& utility, ScoredCandidate& candidate);

}  // namespace fleetmap::planner
