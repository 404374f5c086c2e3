#pragma once
// What the planner service must remember across a restart (issue 5, section 2), as values: the
// core emits one JournalEvent per change of its state that does not come back by itself, and
// replays them in order to rebuild the identical state (PlannerService::Replay). The node writes
// them to disk (central_planner/node/planner_journal.hpp) before it publishes anything that
// depends on them. Regions and assignments carry everything; a state only when it ended the
// move in progress or brought a lost robot back (the heartbeats that follow a restart give the
// rest); a lost robot and an edge left out of U_f (unobservable or unreachable) by what the
// decision saw then; the outcome once the exploration decided it (an interrupted or timed-out
// run is not finished: a planner restarted on its journal goes on).
#include <cstdint>
#include <string>

#include "shared/exploration/exploration_options.hpp"
#include "shared/geometry/pose.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::planner {

enum class JournalKind : std::uint8_t {
  kRegion = 1,        // M.add(P_n): region
  kState = 2,         // state that ended the move or returned a lost robot
  kAssignment = 3,    // assignment, decision fields and the attempt's free-edge mark
  kRobotLost = 4,     // robot_id
  kUnobservable = 5,  // midpoint of an edge that left U_f
  kFinished = 6,      // outcome and reason decided by the exploration (not an interruption)
};

struct JournalEvent {
  JournalKind kind = JournalKind::kRegion;
  messages::VisibilityRegion region;
  std::uint64_t source = 0;  // kRegion: the sender's opaque key (its DDS writer), 0 unknown
  messages::RobotState state;
  messages::GoalAssignment assignment;
  bool own_region = false;            // kAssignment: chosen by the own-region priority
  double decision_ms = 0.0;           // kAssignment
  std::uint64_t free_edges = 0;       // kAssignment: |U_f| at the decision
  bool has_attempt = false;           // kAssignment: the attempt counted at `midpoint`
  geometry::Vec2 midpoint{0.0, 0.0};  // kAssignment, kUnobservable
  double attempt_length_m = -1.0;     // kAssignment: the attempt's edge length (< 0 unknown)
  std::uint32_t robot_id = 0;         // kRobotLost
  exploration::Outcome outcome = exploration::Outcome::kRunning;  // kFinished
  std::string reason;                                             // kFinished
};

}  // namespace fleetmap::planner
