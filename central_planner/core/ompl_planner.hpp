#pragma once
// The sampling-based alternative to the visibility graph for admissible paths (issue 3,
// section 2): OMPL's RRTConnect (Kuffner and LaValle 2000) or PRM* (Karaman and Frazzoli 2011)
// in R^2 bounded by the safe region's box. A state is valid when the point lies in the region,
// and every motion is checked by an exact MotionValidator built on RegionIndex::SegmentInside,
// because OMPL's default discrete checker lets paths cut corners (ARCHITECTURE.md: 17 of 20
// simplified paths failed an exact test). OMPL stays inside ompl_planner.cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "central_planner/core/path_planner.hpp"

namespace fleetmap::planner {

// Options of OmplPathPlanner.
struct OmplPlannerOptions {
  PathPlannerKind algorithm = PathPlannerKind::kOmplRrtConnect;  // or kOmplPrmStar
  // Per query. RRTConnect stops at its first solution; PRM* improves its roadmap until then.
  double time_limit_s = 0.05;
  // Seeds OMPL's global RNG once per process (ompl::RNG::setSeed, before any planner exists)
  // and, mixed with the query's start and goal, the state sampler and path simplifier of each
  // query, so that RRTConnect gives the same path for the same query whenever it finishes
  // inside the time limit.
  std::uint64_t seed = 1;
};

// OMPL planner over one fixed region. Each query clears the planner (no roadmap reuse), so a
// query's answer does not depend on earlier ones. Queries are serialised by a mutex.
class OmplPathPlanner final : public PathPlanner {
 public:
  // Throws std::invalid_argument on an empty or degenerate region, a non-positive time limit
  // or an algorithm that is not an OMPL one.
  OmplPathPlanner(const geometry::MultiPolygon& safe_region, const OmplPlannerOptions& options);
  ~OmplPathPlanner() override;

  // kFound with a simplified path that passed the exact admissibility check; kNoPath when OMPL
  // found none within the time limit (or, never seen, the simplified path failed the check).
  PathResult ShortestPath(const geometry::Vec2& from, const geometry::Vec2& to) const override;
  std::string Name() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fleetmap::planner
