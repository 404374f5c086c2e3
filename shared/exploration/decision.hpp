#pragma once
// Internal to the exploration library: what one SELECT_NEW_POS call of the loop holds alive
// (the scene members refer to it): the safe region C_r- of the current map (paper section 4),
// its full edges and the admissible-path planner built on it. With a limited field of view
// the robot stands at the apex of its own visibility region, on the border of the map and
// outside C_r-: paths then start at the anchor, the closest point of C_r-, reached by a short
// escape segment that lies inside the explored map (the robot's own footprint is free).
#include <memory>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "shared/exploration/exploration_loop.hpp"

namespace fleetmap::exploration {

struct ExplorationRun::Decision {
  geometry::MultiPolygon safe_region;
  std::vector<geometry::Segment> full_edges;
  std::unique_ptr<planner::PathPlanner> planner;
  geometry::Vec2 anchor{0.0, 0.0};
  bool has_anchor = false;
};

// The anchor for a robot at `here`: `here` itself when it lies in the safe region, else the
// closest point of the safe region, moved 1 mm inward, when it is at most max_escape_m away
// and the escape segment lies inside `explored`. False when there is none.
bool FindAnchor(const geometry::MultiPolygon& safe, const geometry::MultiPolygon& explored,
                const geometry::Vec2& here, double max_escape_m, geometry::Vec2& anchor);

}  // namespace fleetmap::exploration
