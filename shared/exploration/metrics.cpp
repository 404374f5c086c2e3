#include "shared/exploration/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "central_planner/core/selection_index.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::exploration {

namespace {

// Walls farther than this from a mapped edge count as this far (a gross mapping error).
constexpr double kWallErrorCapM = 5.0;

// Distance travelled when the coverage first reached `level`, or -1.
double DistanceTo(const std::vector<CoveragePoint>& curve, double level) {
  for (const CoveragePoint& p : curve)
    if (p.coverage >= level) return p.distance_m;
  return -1.0;
}

double LocalizationError(const std::vector<SensingRecord>& sensing) {
  if (sensing.empty()) return 0.0;
  double sum = 0.0;
  for (const SensingRecord& s : sensing)
    sum += (s.estimate.Translation() - s.truth.Translation()).norm();
  return sum / static_cast<double>(sensing.size());
}

}  // namespace

Quantiles Summarise(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
  };
  return {at(0.5), at(0.99)};
}

double Coverage(const geometry::MultiPolygon& explored, const geometry::MultiPolygon& reachable,
                double reachable_area) {
  if (!(reachable_area > 0.0) || explored.empty()) return 0.0;
  return geometry::Area(geometry::Intersection(explored, reachable)) / reachable_area;
}

double Iou(const geometry::MultiPolygon& a, const geometry::MultiPolygon& b) {
  const double uni = geometry::Area(geometry::Union(a, b));
  if (!(uni > 0.0)) return 0.0;
  return geometry::Area(geometry::Intersection(a, b)) / uni;
}

double WallError(const std::vector<geometry::Segment>& edges,
                 const std::vector<geometry::Segment>& walls, double step_m) {
  if (edges.empty() || walls.empty()) return 0.0;
  const planner::SegmentIndex index(walls, 1.0);
  double sum = 0.0;
  std::size_t n = 0;
  for (const geometry::Segment& e : edges) {
    const auto pieces = static_cast<std::size_t>(std::ceil(e.Length() / step_m));
    for (std::size_t k = 0; k <= pieces; ++k) {
      const double t = pieces == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(pieces);
      sum += index.Distance(e.a + t * (e.b - e.a), kWallErrorCapM);
      ++n;
    }
  }
  return sum / static_cast<double>(n);
}

RunMetrics ComputeMetrics(const ExplorationRun& run) {
  RunMetrics m;
  const map::UnionMap& map = run.map().union_map();
  m.outcome = ToString(run.outcome());
  m.reason = run.reason();
  m.reachable_area_m2 = run.reachable_area();
  m.explored_area_m2 = map.ExploredArea();
  m.coverage = Coverage(map.Explored(), run.reachable(), run.reachable_area());
  for (const StepRecord& s : run.steps())
    m.coverage_curve.push_back({s.distance_m, s.sensing_operations, s.coverage});
  m.coverage_curve.push_back({run.distance_m(), run.sensing().size(), m.coverage});
  m.distance_m = run.distance_m();
  m.distance_to_90_m = DistanceTo(m.coverage_curve, 0.90);
  m.distance_to_99_m = DistanceTo(m.coverage_curve, 0.99);
  m.sensing_operations = run.sensing().size();
  m.steps = run.steps().size();
  m.rotation_rad = run.rotation_rad();
  m.map_iou = Iou(map.Explored(), run.reachable());
  m.wall_error_m = WallError(map.FullEdges(), run.world().Segments());
  m.localization_error_m = LocalizationError(run.sensing());
  m.decision_ms = Summarise(run.decision_ms());
  m.overlap = 0.0;  // one robot: the sum of per-robot areas equals the union
  m.safe_region_violations = run.safety().safe_region_violations;
  m.wall_crossings = run.safety().wall_crossings;
  m.glimpses = run.glimpses();
  m.turn_arounds = run.turn_arounds();
  m.glimpse_distance_m = run.glimpse_distance_m();
  m.matches_accepted = run.belief().matches_accepted();
  m.matches_attempted = run.belief().matches_attempted();
  m.match_audit = run.match_audit();
  m.robots.push_back({run.options().robot_id, m.distance_m, m.sensing_operations,
                      m.explored_area_m2});
  m.free_edges = run.free_edge_report();
  return m;
}

}  // namespace fleetmap::exploration
