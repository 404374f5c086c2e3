#pragma once
// EXPLORATION(R, W) of the paper (section 3, "Map Building algorithm"), one simulated robot in
// one process, deterministic for a seed (issue 3, section 4):
//   1. P_n <- TAKE_PERCEPTION(R, W)     scan + camera at the TRUE pose, pipeline at the ESTIMATE
//   2. M.add(P_n)                       union map, landmarks, roadmap milestone
//   3. U_f <- ID_UNXP_AREAS(M)          the map's free edges
//   4. U_f empty: return M, OK; else (a) SELECT_NEW_POS (planner::SelectWithStrategy; the
//      glimpse callback really drives the robot to each of the m best in turn and perceives),
//      (b) NOVALID: return M, NOK with the reason, (c) R.move along the admissible path inside
//      the safe region C_r- (paper section 4), (d) goto 1.
// The ground truth (simulated_robot.hpp) and what the robot knows (robot_belief.hpp) are kept
// apart: planning uses only the estimate and the map; the truth executes the commanded motions
// and is used for the safety checks and the metrics.
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "central_planner/core/selection_index.hpp"
#include "shared/exploration/decision_context.hpp"
#include "shared/exploration/exploration_map.hpp"
#include "shared/exploration/exploration_options.hpp"
#include "shared/exploration/match_audit.hpp"
#include "shared/exploration/robot_belief.hpp"
#include "shared/exploration/simulated_robot.hpp"
#include "shared/exploration/unexplored_edges.hpp"

namespace fleetmap::exploration {

// One sensing operation, for the localisation metric and the figures.
struct SensingRecord {
  geometry::Pose2 truth;
  geometry::Pose2 estimate;  // after the scan-match correction, when accepted
  bool glimpse = false;
  bool match_accepted = false;
};

// Safety checks made on every move (issue 3: "never drives a robot outside C_r-").
struct SafetyCounters {
  std::size_t paths_checked = 0;
  std::size_t safe_region_violations = 0;  // planned path not admissible in C_r- of the map
  std::size_t wall_crossings = 0;          // true motion segment touching a true wall
};

// One run of EXPLORATION(R, W): owns the world, the simulated robot, the robot's belief and
// the map; Step() is one iteration of the paper's loop, Run() loops to OK or NOK.
class ExplorationRun {
 public:
  // The start pose is the world's first start pose, else one picked with the seed. Throws
  // std::invalid_argument on bad options or when no start pose can be found.
  ExplorationRun(world::World world, config::SensorConfig sensors, ExplorationOptions options);
  ~ExplorationRun();
  // The simulated robot refers to the owned world: not copyable, not movable.
  ExplorationRun(const ExplorationRun&) = delete;
  ExplorationRun& operator=(const ExplorationRun&) = delete;

  // One iteration of EXPLORATION (steps 1 to 4); kRunning while the loop goes on.
  Outcome Step();
  // Steps until the outcome is decided; `progress` is called after every step.
  Outcome Run(const std::function<void(const StepRecord&)>& progress = {});

  Outcome outcome() const { return outcome_; }
  const std::string& reason() const { return reason_; }
  const world::World& world() const { return world_; }
  const ExplorationOptions& options() const { return options_; }
  const ExplorationMap& map() const { return map_; }
  const geometry::MultiPolygon& reachable() const { return reachable_; }
  double reachable_area() const { return reachable_area_; }
  const std::vector<StepRecord>& steps() const { return steps_; }
  const std::vector<SensingRecord>& sensing() const { return sensing_; }
  const std::vector<geometry::Pose2>& true_trajectory() const { return true_trajectory_; }
  const std::vector<geometry::Pose2>& estimated_trajectory() const { return estimated_trajectory_; }
  const messages::VisibilityRegion& last_region() const { return last_region_; }
  const std::vector<double>& decision_ms() const { return decision_ms_; }
  const std::vector<FreeEdgeReport>& free_edge_report() const { return free_edge_report_; }
  // U_f of the last step (the map's free edges minus those given up).
  const std::vector<map::FreeEdge>& unexplored() const { return unexplored_.edges(); }
  const SafetyCounters& safety() const { return safety_; }
  const MatchAudit& match_audit() const { return match_audit_; }
  const RobotBelief& belief() const { return *belief_; }
  double distance_m() const { return distance_m_; }
  double rotation_rad() const { return rotation_rad_; }
  double glimpse_distance_m() const { return glimpse_distance_m_; }
  std::size_t glimpses() const { return glimpses_; }
  std::size_t turn_arounds() const { return turned_around_at_.size(); }

 private:
  struct Sensed {
    messages::VisibilityRegion region;
    std::uint32_t milestone = 0;
  };
  struct Decision;  // the safe region and path planner of one SELECT_NEW_POS (decision.hpp)

  Sensed Sense(bool glimpse);
  // Steps 3-4b: U_f, OK when empty, SELECT_NEW_POS, NOK on NOVALID; true when the robot moves.
  bool Decide(StepRecord& record, Decision& decision, planner::SelectResult& selected);
  planner::SelectResult Select(Decision& decision);
  planner::GlimpseResult Glimpse(const Decision& decision, const geometry::Pose2& target);
  void MoveTo(const Decision& decision, const planner::SelectResult& selected);
  // The path from `start` (the last glimpse) to the selected goal, else back to the selected
  // path's start and along it; empty when the planner finds neither.
  std::vector<geometry::Vec2> Replan(const Decision& decision, const geometry::Vec2& start,
                                     const planner::SelectResult& selected) const;
  void CheckPlannedPath(const Decision& decision, const std::vector<geometry::Vec2>& path);
  void Drive(const std::vector<geometry::Vec2>& path, double goal_heading);
  void DriveTo(const geometry::Vec2& target);
  void Turn(double heading);
  void Command(const sim::OdometryMotion& motion);
  // One piece of a command: execute, localise, record.
  void CommandPiece(const sim::OdometryMotion& motion);
  void Finish(Outcome outcome, std::string reason);
  // ID_UNXP_AREAS: the map's free edges minus those given up (options' max_edge_attempts).
  // Leaves the edges of U_f for which RDN_SAMPLE keeps no position out of later U_f; true
  // when it left out any.
  bool DropUnobservable();
  // Recovery after a failed SELECT_NEW_POS (as navigation2's spin behaviour): a robot that
  // stands outside C_r- with no safe point a hop away (e.g. 0.3 m from a wall's end, facing
  // it: KTH 50057024, seed 2, ended "OK" at 0.49 % after one scan, every free edge
  // unreachable) turns by pi where it stands and perceives again, once per position (within
  // attempt_radius_m). True when it did; the caller selects again.
  bool TurnAroundWhenStuck(const Decision& decision);
  double CurrentCoverage() const;

  world::World world_;
  ExplorationOptions options_;
  std::unique_ptr<planner::SegmentIndex> wall_index_;  // true walls, for the checks
  geometry::MultiPolygon reachable_;
  double reachable_area_ = 0.0;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<RobotBelief> belief_;
  ExplorationMap map_;
  Rng planner_rng_;
  DecisionMemory decision_memory_;  // C_r-'s tiles and graph from the last decision
  DecisionMemory narrow_memory_;    // the same for the narrow margin's decisions
  bool narrow_ = false;             // this decision uses options_.narrow_margin_m
  Outcome outcome_ = Outcome::kRunning;
  std::string reason_;
  std::vector<StepRecord> steps_;
  std::vector<SensingRecord> sensing_;
  std::vector<geometry::Pose2> true_trajectory_;
  std::vector<geometry::Pose2> estimated_trajectory_;
  std::vector<double> decision_ms_;
  std::vector<FreeEdgeReport> free_edge_report_;
  std::vector<messages::VisibilityRegion> pending_regions_;
  UnexploredEdges unexplored_;  // U_f of the current step and the edges given up
  messages::VisibilityRegion last_region_;
  SafetyCounters safety_;
  MatchAudit match_audit_;
  std::uint32_t last_milestone_ = 0;
  bool has_milestone_ = false;
  std::vector<geometry::Vec2> driven_path_;  // since the last milestone
  double distance_m_ = 0.0;
  double rotation_rad_ = 0.0;
  double glimpse_distance_m_ = 0.0;
  std::size_t glimpses_ = 0;
  std::size_t glimpses_in_decision_ = 0;
  double glimpse_seconds_ = 0.0;  // wall time inside glimpse callbacks (not decision time)
  std::vector<geometry::Vec2> turned_around_at_;  // TurnAroundWhenStuck's positions
};

}  // namespace fleetmap::exploration
