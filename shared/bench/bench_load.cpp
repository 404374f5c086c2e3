#include "shared/bench/bench_load.hpp"

#include <stdexcept>

#include "shared/common/errors.hpp"

namespace fleetmap::bench {
namespace {

using nlohmann::json;

template <typename T>
T Get(const json& j, const char* key, T fallback) {
  if (!j.contains(key) || j.at(key).is_null()) return fallback;
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw std::invalid_argument(std::string("key '") + key + "': wrong type");
  }
}

exploration::EdgeVerdict VerdictFromName(const std::string& name) {
  for (const auto v :
       {exploration::EdgeVerdict::kTooSmall, exploration::EdgeVerdict::kNoValidCandidate,
        exploration::EdgeVerdict::kUnreachable, exploration::EdgeVerdict::kNotReached,
        exploration::EdgeVerdict::kGivenUp})
    if (name == exploration::ToString(v)) return v;
  throw std::invalid_argument("free_edges: unknown reason '" + name + "'");
}

FleetFigures FleetFromJson(const json& j) {
  FleetFigures f;
  f.latency_ms_median = Get<double>(j, "latency_ms_median", 0.0);
  f.latency_ms_p99 = Get<double>(j, "latency_ms_p99", 0.0);
  f.planner_cpu_ms_per_decision = Get<double>(j, "planner_cpu_ms_per_decision", 0.0);
  f.planner_rss_mib = Get<double>(j, "planner_rss_mib", 0.0);
  f.agent_rss_mib_max = Get<double>(j, "agent_rss_mib_max", 0.0);
  return f;
}

RunResult RunFromJson(const json& j) {
  RunResult r;
  r.spec.id = Get<std::string>(j, "id", "");
  r.spec.world_name = Get<std::string>(j, "world", "");
  r.spec.world_path = Get<std::string>(j, "world_path", "");
  r.spec.strategy = Get<std::string>(j, "strategy", "");
  r.spec.planner_strategy = StrategyFromName(r.spec.strategy);
  r.spec.seed = Get<std::uint64_t>(j, "seed", 1);
  // The label is the stem of the path plus the overrides; without the fields (older files)
  // a path named after the label gives the same label.
  r.spec.sensor.path =
      Get<std::string>(j, "sensor_path", Get<std::string>(j, "sensor", "") + ".yaml");
  r.spec.sensor.fov_deg = Get<double>(j, "sensor_fov_override_deg", 0.0);
  r.spec.sensor.range_m = Get<double>(j, "sensor_range_override_m", 0.0);
  r.spec.matching = Get<bool>(j, "matching", true);
  r.spec.odometry_noise = Get<bool>(j, "odometry_noise", true);
  r.spec.odometry_noise_scale = Get<double>(j, "odometry_noise_scale", 1.0);
  r.spec.max_steps = Get<std::size_t>(j, "max_steps", r.spec.max_steps);
  r.spec.max_seconds = Get<double>(j, "max_seconds", 0.0);
  r.fov_deg = Get<double>(j, "fov_deg", 0.0);
  r.range_m = Get<double>(j, "range_m", 0.0);
  r.seconds = Get<double>(j, "seconds", 0.0);
  r.timed_out = Get<bool>(j, "timed_out", false);
  r.error = Get<std::string>(j, "error", "");
  r.spec.robots = Get<std::size_t>(j, "robots", 0);
  if (j.contains("fleet")) r.fleet = FleetFromJson(j.at("fleet"));
  if (j.contains("metrics")) r.metrics = MetricsFromJson(j.at("metrics"));
  for (const json& d : j.value("decisions", json::array()))
    r.decisions.push_back({d.at(0).get<std::size_t>(), d.at(1).get<double>()});
  return r;
}

}  // namespace

exploration::RunMetrics MetricsFromJson(const json& j) {
  exploration::RunMetrics m;
  m.outcome = Get<std::string>(j, "outcome", "");
  m.reason = Get<std::string>(j, "reason", "");
  m.coverage = Get<double>(j, "coverage", 0.0);
  m.distance_m = Get<double>(j, "distance_m", 0.0);
  m.distance_to_90_m = Get<double>(j, "distance_to_90_m", -1.0);
  m.distance_to_99_m = Get<double>(j, "distance_to_99_m", -1.0);
  m.sensing_operations = Get<std::size_t>(j, "sensing_operations", 0);
  m.steps = Get<std::size_t>(j, "steps", 0);
  m.rotation_rad = Get<double>(j, "rotation_rad", 0.0);
  m.map_iou = Get<double>(j, "map_iou", 0.0);
  m.wall_error_m = Get<double>(j, "wall_error_m", 0.0);
  m.localization_error_m = Get<double>(j, "localization_error_m", 0.0);
  const json decision = j.value("decision_ms", json::object());
  m.decision_ms = {Get<double>(decision, "median", 0.0), Get<double>(decision, "p99", 0.0)};
  m.overlap = Get<double>(j, "overlap", 0.0);
  m.reachable_area_m2 = Get<double>(j, "reachable_area_m2", 0.0);
  m.explored_area_m2 = Get<double>(j, "explored_area_m2", 0.0);
  m.turn_arounds = Get<std::size_t>(j, "turn_arounds", 0);
  for (const json& r : j.value("robots", json::array()))
    m.robots.push_back({Get<std::uint32_t>(r, "id", 0), Get<double>(r, "distance_m", 0.0),
                        Get<std::size_t>(r, "sensing_operations", 0),
                        Get<double>(r, "explored_area_m2", 0.0)});
  m.safe_region_violations = Get<std::size_t>(j, "safe_region_violations", 0);
  m.wall_crossings = Get<std::size_t>(j, "wall_crossings", 0);
  m.glimpses = Get<std::size_t>(j, "glimpses", 0);
  m.glimpse_distance_m = Get<double>(j, "glimpse_distance_m", 0.0);
  const json matches = j.value("scan_matches", json::object());
  m.matches_attempted = Get<std::size_t>(matches, "attempted", 0);
  m.matches_accepted = Get<std::size_t>(matches, "accepted", 0);
  for (const json& p : j.value("coverage_curve", json::array()))
    m.coverage_curve.push_back({Get<double>(p, "distance_m", 0.0),
                                Get<std::size_t>(p, "sensing_operations", 0),
                                Get<double>(p, "coverage", 0.0)});
  for (const json& e : j.value("free_edges", json::array())) {
    exploration::FreeEdgeReport f;
    f.id = Get<std::uint64_t>(e, "id", 0);
    f.length_m = Get<double>(e, "length_m", 0.0);
    f.verdict = VerdictFromName(Get<std::string>(e, "reason", ""));
    f.candidates = Get<std::size_t>(e, "candidates", 0);
    m.free_edges.push_back(f);
  }
  return m;
}

std::vector<RunResult> RunsFromJson(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("runs") || !j.at("runs").is_array())
    throw InputError(source, "expected an object with a 'runs' array");
  std::vector<RunResult> out;
  for (std::size_t i = 0; i < j.at("runs").size(); ++i) {
    try {
      out.push_back(RunFromJson(j.at("runs").at(i)));
    } catch (const std::exception& e) {
      throw InputError(source, "runs[" + std::to_string(i) + "]", e.what());
    }
  }
  return out;
}

}  // namespace fleetmap::bench
