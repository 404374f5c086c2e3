#pragma once
// What one SELECT_NEW_POS decision holds alive (the selection scene refers to it), shared by
// the in-process run and the multi-robot planner service: the safe region C_r- of the current
// map (paper section 4), the map's full edges and the admissible-path planner built on C_r-.
// With a limited field of view a robot stands at the apex of its own visibility region, on the
// border of the map and outside C_r-: its paths start at the anchor, the closest point of C_r-,
// reached by a short escape segment that lies inside the explored map.
#include <memory>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/selection_scene.hpp"
#include "central_planner/core/visibility_graph_memory.hpp"
#include "shared/geometry/tiled_erosion.hpp"
#include "shared/map/union_map.hpp"

namespace fleetmap::exploration {

struct DecisionContext {
  geometry::MultiPolygon safe_region;
  std::vector<geometry::Segment> full_edges;
  std::unique_ptr<planner::PathPlanner> planner;  // null when the safe region is empty
};

// What a caller's last decision leaves for its next: the tiles of C_r- and the visibility
// graph on it. Each gives what building afresh gives, faster when the map changed in places.
struct DecisionMemory {
  geometry::ErosionTiles erosion;
  planner::VisibilityGraphMemory graph;
};

// C_r- of `map` (erosion by radius + margin), its full edges and, when C_r- is not empty, the
// visibility-graph path planner on it, both from `memory` when given (then updated).
void BuildDecisionContext(const map::UnionMap& map, const planner::SafeRegionOptions& safe,
                          DecisionContext& context, DecisionMemory* memory = nullptr);

// The anchor for a robot at `here`: `here` itself when it lies in the safe region, else the
// closest point of the safe region, moved 1 mm inward, when it is at most max_escape_m away
// and the escape segment lies inside `explored`. False when there is none.
bool FindAnchor(const geometry::MultiPolygon& safe, const geometry::MultiPolygon& explored,
                const geometry::Vec2& here, double max_escape_m, geometry::Vec2& anchor);

// The selection scene of `map` with `free_edges` as U_f; `context` must outlive it.
planner::SelectionScene MakeScene(const map::UnionMap& map,
                                  const std::vector<map::FreeEdge>& free_edges,
                                  const std::vector<messages::MapLandmark>& landmarks,
                                  const DecisionContext& context);

}  // namespace fleetmap::exploration
