#pragma once
// Options and outcome types of the in-process exploration run (issue 3, section 4): one
// simulated robot driving the paper's EXPLORATION(R, W) loop (section 3, "Map Building
// algorithm") with SELECT_NEW_POS and the safe region of section 4. Plain structs, no I/O.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "central_planner/core/strategies.hpp"
#include "central_planner/core/uncertainty.hpp"
#include "robot_agent/core/perception_pipeline.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/map/union_map.hpp"

namespace fleetmap::exploration {

// Everything that configures one run besides the world and the sensor configuration. The
// strategy carries the step-2 mode of the paper's two-step evaluation: kPaperGlimpse (the
// robot really goes to the m best, "a glimpse from the threshold of several doors") or
// kPaperPredicted (perception predicted from the map); the baselines have no step 2.
struct ExplorationOptions {
  double robot_radius_m = 0.25;
  // Safe region C_r- = erosion by radius + margin (YAML robot.safety_margin_m). Gaps narrower
  // than 2 (radius + margin) are impassable although the coverage denominator (a disc of the
  // radius) counts what lies behind them: 0510030941's band north of its rooms is behind a
  // 0.57 m gap. 0.02 m everywhere reaches it, but with odometry noise 0.05 m mapped the demo
  // floor better in 4 of 4 seeds, hence narrow_margin_m (docs/benchmark.md, problem 7).
  double margin_m = 0.05;
  // A decision that finds no goal with margin_m is tried once more with this smaller margin
  // (YAML robot.narrow_margin_m) before edges are given up, so that the robot takes a gap
  // narrower than 2 (radius + margin_m) only when nothing else is left; its path stays inside
  // that decision's C_r-. Negative: off.
  double narrow_margin_m = 0.01;
  std::size_t max_steps = 400;      // EXPLORATION iterations before giving up (NOK)
  std::uint64_t seed = 1;           // every random stream of the run derives from it
  planner::Strategy strategy = planner::Strategy::kPaperGlimpse;
  bool matching_enabled = true;     // scan matching (paper 3.3) corrects the odometry
  bool odometry_noise = true;       // false: the estimate follows the truth exactly
  // Multiplies the sensor configuration's odometry variances (alpha1..alpha4); 1 keeps them.
  double odometry_noise_scale = 1.0;
  double speed_m_per_s = 0.5;       // turns distance into the stamps of the messages
  double max_motion_step_m = 1.0;   // longer path segments are driven in pieces this long
  std::uint32_t robot_id = 1;
  // ID_UNXP_AREAS leaves out a free edge after the robot was sent this many times to look at
  // it (a position chosen for it, within attempt_radius_m of its midpoint) and it is still
  // free: the sensor cannot resolve it from C_r- (a sliver in a wall corner, a wall end seen
  // edge-on). The paper's loop would otherwise never return. 0 disables.
  // edge_change_m > 0: a visit counts only toward the edge as it was; once its length changed
  // by more than this, the visit extended or cut it, and the new edge gets visits of its own.
  // 0 (default): every visit near the midpoint counts. 0.5 made every KTH floor end OK with
  // exact localisation, but with scan matching on the free edges' lengths jitter, edges are
  // revisited, and more runs lose their position (docs/benchmark.md, problem 4).
  std::size_t max_edge_attempts = 2;
  double attempt_radius_m = 0.5;
  double edge_change_m = 0.0;
  // The paper returns NOK as soon as SELECT_NEW_POS finds no valid position (NOVALID). On real
  // maps the last free edges are often artefacts no position can observe (a free chain lying
  // along a wall seen at a grazing angle), or border space seen through a gap that no
  // admissible path reaches. With strict_novalid false, such edges (RDN_SAMPLE keeps no
  // position for them, or no robot has an admissible path to any of its positions) leave U_f
  // and the selection is repeated; the termination report lists them as no_valid_candidate or
  // unreachable. true: the paper's rule as written.
  bool strict_novalid = false;
  // When nothing could leave U_f, SELECT_NEW_POS is repeated this many times with fresh random
  // draws (with strict_novalid false): a few valid positions that all lie in pockets of C_r-
  // cut off from every robot say little about the free edge itself. When the last retry finds
  // nothing either, every edge left in U_f leaves it as unobservable, and the run ends OK with
  // them in the report (still NOK when SELECT_NEW_POS never ran: C_r- empty, or no robot
  // could reach it).
  std::size_t selection_retries = 2;
  planner::StrategyOptions selection;       // sensor model is filled from the laser
  planner::UncertaintyOptions uncertainty;  // Gamma of equation 1
  map::UnionMapOptions map;
  agent::PerceptionPipelineOptions pipeline;  // fit / region are taken from the sensors
  // Polled after every step; when it reads true the run stops (NOK, "interrupted").
  const std::atomic<bool>* stop_flag = nullptr;
};

// Throws std::invalid_argument naming the field when an option is out of range.
void Validate(const ExplorationOptions& options);

// EXPLORATION's answer: OK when no free edge is left, NOK otherwise.
enum class Outcome : std::uint8_t { kRunning, kOk, kNok };
const char* ToString(Outcome outcome);

// Why a free edge left at the end was not visited.
enum class EdgeVerdict : std::uint8_t {
  kTooSmall,           // shorter than the map's min_free_edge_m (ignored by design)
  kNoValidCandidate,   // RDN_SAMPLE kept no position for it
  kUnreachable,        // valid positions, but no admissible path inside C_r-
  kNotReached,         // reachable, but the run stopped first (max steps, interrupt, NOK)
  kGivenUp,            // looked at max_edge_attempts times and still free
};
const char* ToString(EdgeVerdict verdict);

// One line of the termination report: a free edge left in the map and its verdict.
struct FreeEdgeReport {
  std::uint64_t id = 0;
  double length_m = 0.0;
  geometry::Vec2 midpoint{0.0, 0.0};
  EdgeVerdict verdict = EdgeVerdict::kTooSmall;
  std::size_t candidates = 0;  // positions RDN_SAMPLE kept for it at the end
};

// One iteration of the loop, for progress lines and curves.
struct StepRecord {
  std::size_t step = 0;
  double coverage = 0.0;             // of the map at the decision
  std::size_t free_edges = 0;
  // Cumulative true motion and sensing operations when `coverage` was measured: before this
  // step's glimpses (their regions count at the next step).
  double distance_m = 0.0;
  std::size_t sensing_operations = 0;
  double decision_ms = 0.0;         // SELECT_NEW_POS (without glimpse travel), 0 when none
  double gamma = 0.0;
  std::string selection;            // the selection's status or reason
};

// Whether a decision that found nothing is tried again with options.narrow_margin_m.
inline bool NarrowMarginApplies(const ExplorationOptions& o) {
  return o.narrow_margin_m >= 0.0 && o.narrow_margin_m < o.margin_m;
}

// The safe region's margin of a decision: narrow_margin_m on its narrow retry, else margin_m.
inline double DecisionMargin(const ExplorationOptions& o, bool narrow) {
  return narrow ? o.narrow_margin_m : o.margin_m;
}

// The sensor file's `robot` section (config/README.md) over the options' defaults.
inline void ApplyRobotBody(const config::RobotBodyConfig& body, ExplorationOptions& o) {
  if (body.safety_margin_m) o.margin_m = *body.safety_margin_m;
  if (body.narrow_margin_m) o.narrow_margin_m = *body.narrow_margin_m;
}

}  // namespace fleetmap::exploration
