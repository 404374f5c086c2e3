#pragma once
// Internal to the exploration library: what one SELECT_NEW_POS call of the loop holds alive,
// the decision context (decision_context.hpp: C_r-, full edges, path planner) plus the robot's
// anchor in C_r- for this decision.
#include "shared/exploration/decision_context.hpp"
#include "shared/exploration/exploration_loop.hpp"

namespace fleetmap::exploration {

struct ExplorationRun::Decision : DecisionContext {
  geometry::Vec2 origin{0.0, 0.0};  // the robot's estimate when the decision was made
  geometry::Vec2 anchor{0.0, 0.0};  // a point of C_r- a straight hop from `origin` (FindAnchor)
  bool has_anchor = false;
};

}  // namespace fleetmap::exploration
