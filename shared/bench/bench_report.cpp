#include "shared/bench/bench_report.hpp"

#include <charconv>
#include <map>

#include "shared/exploration/exploration_json.hpp"

namespace fleetmap::bench {
namespace {

std::string Num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 8);
  return std::string(buf, res.ptr);
}

std::vector<std::string> Row(const RunResult& r) {
  const exploration::RunMetrics& m = r.metrics;
  const RunSpec& s = r.spec;
  return {s.id,
          s.world_name,
          s.strategy,
          std::to_string(s.seed),
          s.sensor.Label(),
          Num(r.fov_deg),
          Num(r.range_m),
          s.matching ? "1" : "0",
          s.odometry_noise ? "1" : "0",
          m.outcome,
          m.reason,
          Num(m.coverage),
          Num(m.distance_m),
          Num(m.distance_to_90_m),
          Num(m.distance_to_99_m),
          std::to_string(m.sensing_operations),
          Num(SensingTo(m, 0.90)),
          Num(SensingTo(m, 0.99)),
          std::to_string(m.steps),
          Num(m.rotation_rad),
          Num(m.map_iou),
          Num(m.wall_error_m),
          Num(m.localization_error_m),
          Num(m.decision_ms.median),
          Num(m.decision_ms.p99),
          std::to_string(m.safe_region_violations),
          std::to_string(m.wall_crossings),
          std::to_string(m.glimpses),
          Num(m.glimpse_distance_m),
          std::to_string(m.matches_accepted),
          std::to_string(m.matches_attempted),
          std::to_string(m.free_edges.size()),
          FreeEdgeVerdicts(m),
          Num(r.seconds),
          std::to_string(s.robots),
          Num(r.fleet.latency_ms_median),
          Num(r.fleet.latency_ms_p99),
          Num(r.fleet.planner_cpu_ms_per_decision),
          Num(r.fleet.planner_rss_mib),
          Num(r.fleet.agent_rss_mib_max)};
}

std::string Line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + CsvField(fields[i]);
  return out + "\n";
}

}  // namespace

nlohmann::json FleetJson(const FleetFigures& f) {
  return {{"latency_ms_median", f.latency_ms_median},
          {"latency_ms_p99", f.latency_ms_p99},
          {"planner_cpu_ms_per_decision", f.planner_cpu_ms_per_decision},
          {"planner_rss_mib", f.planner_rss_mib},
          {"agent_rss_mib_max", f.agent_rss_mib_max}};
}

const std::vector<std::string>& RunsCsvColumns() {
  static const std::vector<std::string> kColumns = {"id",
                                                    "world",
                                                    "strategy",
                                                    "seed",
                                                    "sensor",
                                                    "fov_deg",
                                                    "range_m",
                                                    "matching",
                                                    "odometry_noise",
                                                    "outcome",
                                                    "reason",
                                                    "coverage",
                                                    "distance_m",
                                                    "distance_to_90_m",
                                                    "distance_to_99_m",
                                                    "sensing_operations",
                                                    "sensing_to_90",
                                                    "sensing_to_99",
                                                    "steps",
                                                    "rotation_rad",
                                                    "map_iou",
                                                    "wall_error_m",
                                                    "localization_error_m",
                                                    "decision_ms_median",
                                                    "decision_ms_p99",
                                                    "safe_region_violations",
                                                    "wall_crossings",
                                                    "glimpses",
                                                    "glimpse_distance_m",
                                                    "matches_accepted",
                                                    "matches_attempted",
                                                    "free_edges_left",
                                                    "free_edge_verdicts",
                                                    "seconds",
                                                    "robots",
                                                    "latency_ms_median",
                                                    "latency_ms_p99",
                                                    "planner_cpu_ms_per_decision",
                                                    "planner_rss_mib",
                                                    "agent_rss_mib_max"};
  return kColumns;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string RunsCsv(const std::vector<RunResult>& results) {
  std::string out = Line(RunsCsvColumns());
  for (const RunResult& r : results) out += Line(Row(r));
  return out;
}

std::string FreeEdgeVerdicts(const exploration::RunMetrics& metrics) {
  std::map<std::string, std::size_t> counts;
  for (const exploration::FreeEdgeReport& e : metrics.free_edges)
    ++counts[exploration::ToString(e.verdict)];
  std::string out;
  for (const auto& [verdict, n] : counts)
    out += (out.empty() ? "" : " ") + verdict + ":" + std::to_string(n);
  return out;
}

nlohmann::json RunsJson(const std::vector<RunResult>& results) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunResult& r : results) {
    nlohmann::json decisions = nlohmann::json::array();
    for (const DecisionSample& d : r.decisions) decisions.push_back({d.regions, d.ms});
    runs.push_back({{"id", r.spec.id},
                    {"world", r.spec.world_name},
                    {"world_path", r.spec.world_path},
                    {"strategy", r.spec.strategy},
                    {"seed", r.spec.seed},
                    {"sensor", r.spec.sensor.Label()},
                    {"sensor_path", r.spec.sensor.path},
                    {"sensor_fov_override_deg", r.spec.sensor.fov_deg},
                    {"sensor_range_override_m", r.spec.sensor.range_m},
                    {"fov_deg", r.fov_deg},
                    {"range_m", r.range_m},
                    {"matching", r.spec.matching},
                    {"odometry_noise", r.spec.odometry_noise},
                    {"odometry_noise_scale", r.spec.odometry_noise_scale},
                    {"max_steps", r.spec.max_steps},
                    {"max_seconds", r.spec.max_seconds},
                    {"seconds", r.seconds},
                    {"timed_out", r.timed_out},
                    {"error", r.error},
                    {"robots", r.spec.robots},
                    {"fleet", FleetJson(r.fleet)},
                    {"metrics", exploration::MetricsToJson(r.metrics)},
                    {"decisions", decisions}});
  }
  return {{"runs", runs}};
}

std::string DecisionCsv(const std::vector<DecisionBin>& bins) {
  std::string out = "regions_lo,regions_hi,decisions,mean_regions,median_ms,p90_ms,max_ms\n";
  for (const DecisionBin& b : bins)
    out += std::to_string(b.lo) + "," + std::to_string(b.hi) + "," + std::to_string(b.count) + "," +
           Num(b.mean_regions) + "," + Num(b.median) + "," + Num(b.p90) + "," + Num(b.max) + "\n";
  return out;
}

}  // namespace fleetmap::bench
