#pragma once
// The central planner of paper section 4 as a pure core (no DDS, no I/O): it keeps the map M
// of all robots' visibility regions (union with FULL/FREE labels, landmarks, roadmap), and
// when the fleet is at rest chooses which robot moves and where, "only a robot is moving at a
// given time, the other robots remain motionless". The state S_t becomes S_t+1 when the
// moving robot reports arrival and its new region is integrated. The DDS node
// (central_planner/node) feeds it validated samples and publishes what it returns.
//
// The multi-robot rule (paper section 4): a robot with a free edge E_fr(q_k) in its own
// visibility region V(q_k) has priority for it; when no robot has one left, a combinatorial
// assignment over equation 1 (fleet_assignment.hpp, Hungarian on -log T terms with admissible
// path lengths) gives each robot a free edge of the union, so two robots never chase the same
// one, and the robot with the best pair moves. Its goal comes from SELECT_NEW_POS restricted to
// that edge; the path is admissible in C_r- of the union.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "central_planner/service/journal_event.hpp"
#include "shared/common/rng.hpp"
#include "shared/exploration/decision_context.hpp"
#include "shared/exploration/exploration_map.hpp"
#include "shared/exploration/exploration_options.hpp"
#include "shared/exploration/unexplored_edges.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::planner {

struct PlannerServiceOptions {
  // Radius, margin, strategy (kPaperPredicted; kPaperGlimpse needs the in-process loop),
  // selection and sensor model, union-map options, edge attempts, seed; max_steps bounds the
  // number of decisions.
  exploration::ExplorationOptions exploration;
  std::size_t expected_robots = 1;  // decisions start once this many robots sent a region
  // Map only (robots driven by someone else, e.g. replayed logs): integrate and publish, never
  // assign; the run ends OK once every robot that took part reports ROBOT_DONE.
  bool map_only = false;
  double own_edge_tolerance_m = 0.05;  // a free edge lies in V(q_k) within this distance
};

// Throws std::invalid_argument naming the field when an option is out of range.
void Validate(const PlannerServiceOptions& options);

// One decision, for logs, latency and the metrics.
struct DecisionRecord {
  std::uint32_t robot_id = 0;
  std::uint64_t goal_id = 0;
  std::size_t regions = 0;     // integrated so far
  std::size_t free_edges = 0;  // U_f
  double decision_ms = 0.0;
  bool own_region = false;  // chosen by the own-region priority, else by the assignment
  std::string selection;    // status or reason
};

// One integrated region, for the figure coloured by robot (the paper's figures 16 and 17) and
// the coverage curve over the fleet's distance.
struct IntegratedRegion {
  std::uint32_t robot_id = 0;
  std::uint64_t sequence = 0;
  geometry::Pose2 pose;
  geometry::LabelledPolygon polygon;
  double fleet_distance_m = 0.0;  // sum of the robots' odometry distances when integrated
};

// What the planner knows of one robot.
struct FleetRobot {
  std::uint32_t id = 0;
  geometry::Pose2 pose;  // latest, from its state or region
  double gamma = 0.0;
  std::uint64_t last_sequence = 0;
  bool has_region = false;
  bool has_state = false;  // a robot takes part once it has sent both a region and a state
  geometry::LabelledPolygon last_region;  // V(q_k)
  std::uint32_t milestone = 0;
  bool has_milestone = false;
  std::size_t regions = 0;
  double odometry_distance_m = 0.0;
  messages::RobotMode mode = messages::RobotMode::kIdle;  // from its latest state
  bool lost = false;  // silent (OnRobotLost) until its next state or region
  bool Active() const { return has_region && has_state && !lost; }
};

// The move in progress: one robot at a time (paper section 4).
struct PlannerMove {
  std::uint32_t robot_id = 0;
  std::uint64_t goal_id = 0;
  std::uint64_t sequence_at_assignment = 0;
  std::vector<geometry::Vec2> path;
  bool arrived = false;
  bool region_seen = false;
  messages::GoalAssignment assignment;
};

// The last region sequence integrated from one sender of one robot (its DDS writer).
struct SourceSequence {
  std::uint32_t robot_id = 0;
  std::uint64_t source = 0;
  std::uint64_t sequence = 0;
};

// Everything a PlannerService holds (issue 5: the planner's snapshot, which replaces the
// journal up to it). PlannerService::Restore(State()) continues the run identically, but for
// the random stream, which is seeded anew.
struct PlannerServiceState {
  exploration::ExplorationMapState map;
  exploration::UnexploredEdgesState unexplored;
  std::vector<FleetRobot> robots;
  std::optional<PlannerMove> move;
  std::uint32_t last_mover = 0;
  std::uint64_t next_goal_id = 1;
  std::size_t regions_integrated = 0;
  std::uint64_t map_version = 0;
  std::size_t safe_region_violations = 0;
  std::size_t robots_lost = 0;
  std::size_t robots_returned = 0;
  std::vector<DecisionRecord> decisions;
  std::vector<IntegratedRegion> regions;
  std::vector<SourceSequence> sources;
  exploration::Outcome outcome = exploration::Outcome::kRunning;
  std::string reason;
};

class PlannerService {
 public:
  explicit PlannerService(PlannerServiceOptions options);

  // M.add(P_n) for a validated region: union, landmarks, a roadmap milestone (and the edge
  // travelled from the robot's previous milestone). Completes the move of the moving robot
  // when this is its region after the assignment and it has reported arrival.
  // `source` is an opaque key of the sender (the node passes its DDS writer's), journaled so a
  // restarted planner recognises the samples it integrated before.
  void OnRegion(const messages::VisibilityRegion& region, std::uint64_t source = 0);
  // A robot's pose, Gamma and mode; ARRIVED for the current goal completes the move (with the
  // region), FAILED for it ends the move as an attempt.
  void OnState(const messages::RobotState& state);

  // When the fleet is at rest and every expected robot has reported (before the first
  // decision; later at least one active robot): the next assignment, or nullopt (waiting,
  // moving, or finished: see outcome()).
  std::optional<messages::GoalAssignment> Decide();
  // Issue 5, robot loss: the robot went silent (the node's heartbeat timeout). It takes no
  // more work and its move, if it was moving, ends as an attempt, so another robot can take
  // the free edge over; what it contributed stays in the map. Its next state or region brings
  // it back. Unknown ids are ignored.
  void OnRobotLost(std::uint32_t robot_id);
  std::size_t robots_lost() const { return robots_lost_; }
  std::size_t robots_returned() const { return robots_returned_; }
  // Ends the run NOK with `reason` (interrupted, a timeout) unless it has ended already.
  void Abort(std::string reason);
  // GOAL_STOP for every known robot (after the outcome is decided).
  std::vector<messages::GoalAssignment> StopAssignments();

  exploration::Outcome outcome() const { return outcome_; }
  const std::string& reason() const { return reason_; }
  std::optional<std::uint32_t> moving_robot() const;
  // Robots that sent both a region and a state (decisions wait for expected_robots of them).
  std::size_t active_robots() const;
  const exploration::ExplorationMap& map() const { return map_; }
  const std::map<std::uint32_t, FleetRobot>& robots() const { return robots_; }
  const std::vector<DecisionRecord>& decisions() const { return decisions_; }
  const std::vector<IntegratedRegion>& regions() const { return regions_; }
  const std::vector<map::FreeEdge>& unexplored() const { return unexplored_.edges(); }
  std::size_t regions_integrated() const { return regions_integrated_; }
  std::uint64_t map_version() const { return map_version_; }
  // Assigned paths that were not admissible in C_r- (expect 0; checked on every decision).
  std::size_t safe_region_violations() const { return safe_region_violations_; }
  const PlannerServiceOptions& options() const { return options_; }
  // The termination report (why each remaining free edge was not visited); filled on finish.
  const std::vector<exploration::FreeEdgeReport>& free_edge_report() const { return report_; }

  // Issue 5, planner restart: the events since the last call, in order, for the journal
  // (journal_event.hpp). Write them before publishing what followed from them.
  std::vector<JournalEvent> TakeJournalEvents();
  // Applies one journaled event as it was applied before the restart (no event is emitted).
  // Replaying a journal into a new service with the same options rebuilds the identical map,
  // U_f and roadmap, and the move in progress.
  void Replay(const JournalEvent& event);
  // After the replay: every robot must be heard from again (a state) or be lost before the
  // next decision, so none is chosen from a pose older than the restart.
  void EndReplay();
  // The whole state, and its restoration into a service with the same options (before any
  // other call; then EndReplay as after a journal). Restore throws std::invalid_argument when
  // the state is inconsistent.
  PlannerServiceState State() const;
  void Restore(const PlannerServiceState& state);
  // True when region `sequence` of `robot_id` from `source` (or an earlier one of that source)
  // was integrated: a restarted planner receives the history of the region topic again.
  bool Integrated(std::uint32_t robot_id, std::uint64_t source, std::uint64_t sequence) const;
  // The assignment of the move in progress (to publish again after a restart).
  std::optional<messages::GoalAssignment> CurrentAssignment() const;

  messages::MapUpdate MapMessage(double stamp) const;
  messages::PlannerStatus Status(double stamp) const;

 private:
  using Move = PlannerMove;

  FleetRobot& Robot(std::uint32_t id);
  void CompleteMoveIfDone();
  std::optional<messages::GoalAssignment> Select(DecisionRecord& record);
  bool DropUnobservable(const std::vector<map::FreeEdge>& edges, std::size_t round);
  // Recovery after a NOVALID (as navigation2's spin behaviour; ExplorationRun's
  // TurnAroundWhenStuck): the first robot that stands outside C_r- with no safe point a hop
  // away, and has not turned at this position (within attempt_radius_m), is sent a goal at
  // its own position turned by pi, to perceive what lies behind it. No free edge is attempted.
  // The positions come back with a journal replay (StartMove), not with a snapshot: a planner
  // restored from one may send a robot one more turn-around.
  std::optional<messages::GoalAssignment> TurnAroundGoal(
      const exploration::DecisionContext& context, double max_escape_m, DecisionRecord& record);
  // After the retries: every edge of U_f leaves it, journaled (false when U_f was empty).
  bool LeaveOutAll();
  // The poses of the active robots (of every known robot when none is active).
  std::vector<geometry::Pose2> FleetPoses() const;
  // The run ends; journaled unless it was aborted from outside (Abort).
  void Finish(exploration::Outcome outcome, std::string reason, bool journal = true);
  void Emit(JournalEvent event);
  void StartMove(const messages::GoalAssignment& goal);

  PlannerServiceOptions options_;
  exploration::ExplorationMap map_;
  exploration::UnexploredEdges unexplored_;
  Rng rng_;
  exploration::DecisionMemory decision_memory_;  // C_r-'s tiles and graph, last decision
  exploration::DecisionMemory narrow_memory_;    // the same for narrow-margin retries
  std::map<std::uint32_t, FleetRobot> robots_;
  std::optional<Move> move_;
  std::uint32_t last_mover_ = 0;
  std::uint64_t next_goal_id_ = 1;
  std::size_t regions_integrated_ = 0;
  std::uint64_t map_version_ = 0;
  std::size_t safe_region_violations_ = 0;
  std::size_t robots_lost_ = 0;
  std::size_t robots_returned_ = 0;
  std::vector<DecisionRecord> decisions_;
  std::vector<IntegratedRegion> regions_;
  std::vector<exploration::FreeEdgeReport> report_;
  exploration::Outcome outcome_ = exploration::Outcome::kRunning;
  std::string reason_;
  std::map<std::pair<std::uint32_t, std::uint64_t>, std::uint64_t> sources_;
  std::vector<JournalEvent> journal_;
  bool replaying_ = false;
  bool resyncing_ = false;  // after EndReplay, until every robot spoke again or was lost
  std::optional<exploration::EdgeMark> attempt_;  // the free edge of the last decision's attempt
  std::vector<geometry::Vec2> turned_around_at_;  // positions of the turn-around goals
};

}  // namespace fleetmap::planner
