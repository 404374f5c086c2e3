#include "central_planner/core/path_planner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "central_planner/core/ompl_planner.hpp"
#include "central_planner/core/visibility_graph.hpp"

namespace fleetmap::planner {

const char* ToString(PathStatus status) {
  switch (status) {
    case PathStatus::kFound: return "found";
    case PathStatus::kStartOutside: return "start_outside";
    case PathStatus::kGoalOutside: return "goal_outside";
    case PathStatus::kNoPath: return "no_path";
  }
  return "unknown";
}

const char* ToString(PathPlannerKind kind) {
  switch (kind) {
    case PathPlannerKind::kVisibilityGraph: return "visibility_graph";
    case PathPlannerKind::kOmplRrtConnect: return "ompl_rrt_connect";
    case PathPlannerKind::kOmplPrmStar: return "ompl_prm_star";
  }
  return "unknown";
}

namespace {

// PathPlanner's default query: one ShortestPath per goal.
class ShortestPathLengths final : public PathLengthQuery {
 public:
  ShortestPathLengths(const PathPlanner& planner, const geometry::Vec2& from)
      : planner_(planner), from_(from) {}
  double Length(const geometry::Vec2& goal) override {
    const PathResult r = planner_.ShortestPath(from_, goal);
    return r.ok() ? r.length_m : std::numeric_limits<double>::infinity();
  }

 private:
  const PathPlanner& planner_;
  geometry::Vec2 from_;
};

}  // namespace

std::unique_ptr<PathLengthQuery> PathPlanner::LengthsFrom(const geometry::Vec2& from) const {
  return std::make_unique<ShortestPathLengths>(*this, from);
}

std::vector<double> PathPlanner::PathLengths(const geometry::Vec2& from,
                                             const std::vector<geometry::Vec2>& goals) const {
  const std::unique_ptr<PathLengthQuery> query = LengthsFrom(from);
  std::vector<double> lengths;
  lengths.reserve(goals.size());
  for (const geometry::Vec2& goal : goals) lengths.push_back(query->Length(goal));
  return lengths;
}

std::unique_ptr<PathPlanner> MakePathPlanner(const geometry::MultiPolygon& safe_region,
                                             const PathPlannerOptions& options,
                                             VisibilityGraphMemory* memory) {
  if (safe_region.empty()) throw std::invalid_argument("MakePathPlanner: empty safe region");
  if (!(options.simplify_tolerance_m >= 0.0) || !std::isfinite(options.simplify_tolerance_m))
    throw std::invalid_argument("MakePathPlanner: simplify_tolerance_m must be >= 0");
  switch (options.kind) {
    case PathPlannerKind::kVisibilityGraph: {
      VisibilityGraphOptions graph;
      graph.simplify_tolerance_m = options.simplify_tolerance_m;
      graph.simplify_above_vertices = options.simplify_above_vertices;
      return std::make_unique<VisibilityGraphPlanner>(safe_region, graph, memory);
    }
    case PathPlannerKind::kOmplRrtConnect:
    case PathPlannerKind::kOmplPrmStar: {
      OmplPlannerOptions ompl;
      ompl.algorithm = options.kind;
      ompl.time_limit_s = options.ompl_time_limit_s;
      ompl.seed = options.seed;
      return std::make_unique<OmplPathPlanner>(safe_region, ompl);
    }
  }
  throw std::invalid_argument("MakePathPlanner: unknown planner kind");
}

}  // namespace fleetmap::planner
