#include "shared/exploration/decision_context.hpp"

#include <algorithm>
#include <limits>

namespace fleetmap::exploration {

void BuildDecisionContext(const map::UnionMap& map, const planner::SafeRegionOptions& safe,
                          DecisionContext& context, DecisionMemory* memory) {
  context.safe_region = planner::ComputeSafeRegion(map.Explored(), safe,
                                                   memory != nullptr ? &memory->erosion : nullptr);
  context.full_edges = map.FullEdges();
  context.planner.reset();
  if (!context.safe_region.empty())
    context.planner = planner::MakePathPlanner(context.safe_region, {},
                                               memory != nullptr ? &memory->graph : nullptr);
}

planner::SelectionScene MakeScene(const map::UnionMap& map,
                                  const std::vector<map::FreeEdge>& free_edges,
                                  const std::vector<messages::MapLandmark>& landmarks,
                                  const DecisionContext& context) {
  return {map.Explored(),      map.Labelled(),       free_edges, context.full_edges,
          landmarks,           context.safe_region,  *context.planner};
}

bool FindAnchor(const geometry::MultiPolygon& safe, const geometry::MultiPolygon& explored,
                const geometry::Vec2& here, double max_escape_m, geometry::Vec2& anchor) {
  if (geometry::Contains(safe, here)) {
    anchor = here;
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  const auto visit = [&](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const geometry::Vec2 c = geometry::ClosestPointOnSegment(here, geometry::Edge(ring, i));
      const double d = (c - here).norm();
      if (d < best) {
        best = d;
        anchor = c;
      }
    }
  };
  for (const geometry::Polygon& p : safe) {
    visit(p.outer);
    for (const geometry::Ring& h : p.holes) visit(h);
  }
  if (!(best <= max_escape_m) || best <= 0.0) return false;
  const geometry::Vec2 dir = (anchor - here) / best;
  anchor += 1e-3 * dir;
  // The robot stands on the map's border (rounded by the union): test the escape from 2 cm in.
  const geometry::Vec2 inside = here + std::min(0.02, 0.5 * best) * dir;
  return geometry::Contains(safe, anchor) && planner::SegmentInside(explored, {inside, anchor});
}

}  // namespace fleetmap::exploration
