#pragma once
// The run metrics of ARCHITECTURE.md ("Metrics"), one definition for tests, `fleetmap explore`
// and the benchmark: coverage of the reachable free space (also as a curve over distance and
// sensing operations), distances to 90 % and 99 % coverage (Explore-Bench's T_90 / T_total),
// sensing operations, rotation, map IoU, wall error, localisation error, decision time,
// overlap, per-robot figures, the outcome and the free-edge report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/exploration/exploration_options.hpp"
#include "shared/exploration/match_audit.hpp"

namespace fleetmap::exploration {

class ExplorationRun;

// area(explored ∩ reachable) / reachable_area (polygon_ops Intersection); 0 when the
// reachable area is not positive.
double Coverage(const geometry::MultiPolygon& explored, const geometry::MultiPolygon& reachable,
                double reachable_area);

// Intersection over union of two regions (0 when both are empty).
double Iou(const geometry::MultiPolygon& a, const geometry::MultiPolygon& b);

// Mean distance from points sampled every `step_m` along `edges` (both ends included) to the
// nearest of `walls`; 0 when there is no edge.
double WallError(const std::vector<geometry::Segment>& edges,
                 const std::vector<geometry::Segment>& walls, double step_m = 0.05);

// One point of the coverage curve (after each step, and at the end).
struct CoveragePoint {
  double distance_m = 0.0;
  std::size_t sensing_operations = 0;
  double coverage = 0.0;
};

// The contract's per-robot entry of `robots`.
struct RobotMetrics {
  std::uint32_t id = 0;
  double distance_m = 0.0;
  std::size_t sensing_operations = 0;
  double explored_area_m2 = 0.0;
};

// decision_ms {median, p99}.
struct Quantiles {
  double median = 0.0;
  double p99 = 0.0;
};

// Median and 99th percentile (nearest rank) of `values`; zeros when empty.
Quantiles Summarise(std::vector<double> values);

// Every figure of one run; metrics.json is its JSON form (exploration_json.hpp).
struct RunMetrics {
  std::string outcome;  // "OK" / "NOK"
  std::string reason;
  double coverage = 0.0;
  double distance_m = 0.0;
  double distance_to_90_m = -1.0;  // -1: never reached
  double distance_to_99_m = -1.0;
  std::size_t sensing_operations = 0;
  std::size_t steps = 0;
  double rotation_rad = 0.0;
  double map_iou = 0.0;       // explored vs the reachable free space
  double wall_error_m = 0.0;  // FULL edges vs the true walls
  double localization_error_m = 0.0;
  Quantiles decision_ms;
  double overlap = 0.0;
  double reachable_area_m2 = 0.0;
  double explored_area_m2 = 0.0;
  std::size_t safe_region_violations = 0;
  std::size_t wall_crossings = 0;
  std::size_t glimpses = 0;
  std::size_t turn_arounds = 0;  // ExplorationRun::TurnAroundWhenStuck
  double glimpse_distance_m = 0.0;
  std::size_t matches_accepted = 0;
  std::size_t matches_attempted = 0;
  MatchAudit match_audit;  // accepted corrections against the truth
  std::vector<RobotMetrics> robots;
  std::vector<CoveragePoint> coverage_curve;
  std::vector<FreeEdgeReport> free_edges;
};

// Everything above for a finished (or interrupted) run.
RunMetrics ComputeMetrics(const ExplorationRun& run);

}  // namespace fleetmap::exploration
