#pragma once
// SELECT_NEW_POS(U_f, R, M) of the paper (section 3): for every free edge u_f in U_f,
// RDN_SAMPLE random positions near it (L_q), then q_nbv = MAXIMIZE(T, L_q) with the utility T
// of equation 1 in the paper's two steps: step 1 scores every candidate on the terms known
// from where the robot stands; step 2 takes the m best and adds the perceptual terms, either
// `predicted` from the map (visibility_prediction.hpp) or by a `glimpse`: "the robot actually
// moves to the m best evaluated positions and selects the best one taking into account
// perceptual information ... as if the robot would take a glimpse from the threshold of
// several doors". NOVALID is a status with the reason, never an exception.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "central_planner/core/candidate_scoring.hpp"
#include "central_planner/core/visibility_prediction.hpp"

namespace fleetmap::planner {

enum class SelectStatus : std::uint8_t {
  kSelected,
  kNoFreeEdge,        // U_f is empty: the exploration is complete (EXPLORATION step 5)
  kNoValidCandidate,  // no sample passed RDN_SAMPLE's tests (or no glimpse was reached)
  kNoAdmissiblePath,  // valid candidates, but none reachable inside C_r-
};
const char* ToString(SelectStatus status);

enum class PerceptionMode : std::uint8_t { kPredicted, kGlimpse };
const char* ToString(PerceptionMode mode);

// What the robot perceived at a glimpse position: the p_j of the landmarks it identified and
// the corners and end points N_e of its region; travelled_m is what going there cost.
// reached = false when the robot could not get there (the candidate drops out of step 2).
struct GlimpseResult {
  bool reached = true;
  std::vector<double> p;
  std::uint32_t n_e = 0;
  double travelled_m = 0.0;
};

// Provided by the exploration loop: moves the robot to the pose and perceives. Called once
// per candidate of the m best, in tour order (nearest neighbour from the robot, then from each
// glimpse position): the robot goes on from one glimpse to the next.
using GlimpseFn = std::function<GlimpseResult(const geometry::Pose2&)>;

struct SelectOptions {
  SensorModel sensor;
  SamplerOptions sampler;
  UtilityOptions utility;
  VisibilityPredictionOptions prediction;
  PerceptionMode mode = PerceptionMode::kPredicted;
  std::size_t m_best = 5;  // the paper's m, >= 1
};

// Throws std::invalid_argument naming the field when any option is out of range.
void Validate(const SelectOptions& options);

struct SelectResult {
  SelectStatus status = SelectStatus::kNoFreeEdge;
  std::string reason;                       // why, when not kSelected; a summary when selected
  geometry::Pose2 pose;                     // q_nbv = [x, y, theta]
  UtilityTerms terms;                       // its terms (with the perceptual ones of step 2)
  double log_t = 0.0;                       // its log T
  double score = 0.0;                       // what was maximised (log T, or a baseline's score)
  std::uint64_t free_edge_id = 0;           // the closest free edge, whose l_v and s_v count
  std::uint64_t sampled_edge_id = 0;        // the free edge it was sampled for and sees
  std::vector<geometry::Vec2> path;         // admissible path from the robot's pose at the call
  std::size_t sampled = 0;                  // draws
  std::size_t valid = 0;                    // draws that passed RDN_SAMPLE's tests
  std::size_t scored = 0;                   // valid and reachable, scored in step 1
  std::size_t unscored = 0;                 // valid, never given a path length (Step1Ranking)
  std::vector<ScoredCandidate> step1_best;  // the m best of step 1, with paths, best first
  double glimpse_distance_m = 0.0;          // travelled by glimpses (kGlimpse)
  bool ok() const { return status == SelectStatus::kSelected; }
};

// The paper's SELECT_NEW_POS. `glimpse` is required in kGlimpse mode. In kGlimpse mode the
// returned path starts where the robot stood at the call; the loop re-plans from where the
// last glimpse left it. Throws std::invalid_argument on bad options or a missing callback.
SelectResult SelectNewPos(const SelectionScene& scene, const RobotContext& robot,
                          const SelectOptions& options, Rng& rng, const GlimpseFn& glimpse = {});

// Building blocks shared with the baseline strategies (strategies.hpp).
// The reason for an empty step 1, or kSelected when there are candidates to rank; `counts`
// after the ranking has handed out its first candidate (or found none).
SelectStatus Step1Outcome(const SelectionScene& scene, const Step1Counts& counts,
                          std::string& reason);
// The candidates of a ranking in order, then nullptr (Step1Ranking::Next, or a vector's).
using RankedFn = std::function<const ScoredCandidate*()>;
// The first `count` candidates of `next` for which AttachPath succeeds.
std::vector<ScoredCandidate> TakeWithPaths(const SelectionScene& scene, const RobotContext& robot,
                                           const SelectOptions& options, const RankedFn& next,
                                           std::size_t count);
// Copies the step-1 counts into `out`.
void SetCounts(const Step1Counts& counts, SelectResult& out);
// A kSelected result for `best`, with the step-1 counts.
SelectResult MakeSelected(const ScoredCandidate& best, const Step1Counts& counts,
                          const SelectOptions& options);

}  // namespace fleetmap::planner
