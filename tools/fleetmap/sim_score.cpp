// ScoreSim: the second half of `fleetmap sim` (sim_launch.hpp): reads what the processes
// wrote, scores it against the ground truth, writes metrics.json and map.svg.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "shared/common/errors.hpp"
#include "shared/exploration/exploration_json.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/sim_figure.hpp"
#include "tools/fleetmap/sim_launch.hpp"
#include "tools/fleetmap/sim_report.hpp"

namespace fleetmap::cli {

namespace {

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::vector<std::string> Caption(const world::World& world, const SimArgs& args,
                                 const exploration::RunMetrics& m) {
  return {"world: " + world.name + ", " + std::to_string(args.robots) + " robots over DDS, " +
              "strategy " + args.strategy + ", seed " + std::to_string(args.seed),
          "outcome " + m.outcome + " (" + m.reason + ")",
          "coverage " + Fixed(100.0 * m.coverage, 1) + " %, " +
              std::to_string(m.sensing_operations) + " sensing operations, " +
              Fixed(m.distance_m, 1) + " m in total, overlap " + Fixed(m.overlap, 2),
          "wall error " + Fixed(100.0 * m.wall_error_m, 1) + " cm, localisation error " +
              Fixed(100.0 * m.localization_error_m, 1) + " cm, map IoU " + Fixed(m.map_iou, 3)};
}

nlohmann::json LatencyJson(const nlohmann::json& planner) {
  const std::vector<double> v = planner.value("latency_ms", std::vector<double>{});
  const exploration::Quantiles q = exploration::Summarise(v);
  return {{"median", q.median}, {"p99", q.p99}, {"count", v.size()}};
}

}  // namespace

SimScore ScoreSim(const SimArgs& args, const world::World& world,
                  const geometry::MultiPolygon& reachable, const SimProcesses& processes) {
  SimResults results;
  try {
    results = ReadSimResults(args.out_dir, args.robots);
  } catch (const InputError& e) {
    spdlog::error("sim: no result: {} (planner exit status {})", e.what(),
                  processes.planner_status);
    return {};
  }
  const exploration::RunMetrics m = ComputeSimMetrics(results, world, reachable);
  nlohmann::json j = exploration::MetricsToJson(m);
  j["world"] = world.name;
  j["strategy"] = args.strategy;
  j["seed"] = args.seed;
  j["domain"] = *args.domain;
  j["robots_requested"] = args.robots;
  j["free_edges"] = results.planner.value("free_edges", nlohmann::json::array());
  j["latency_ms"] = LatencyJson(results.planner);
  j["rejects"] = results.planner.value("rejects", nlohmann::json::object());
  j["robots_lost"] = results.planner.value("robots_lost", 0);
  j["robots_returned"] = results.planner.value("robots_returned", 0);
  j["regions_already_journaled"] =
      results.planner.value("samples", nlohmann::json::object()).value("already_journaled", 0);
  j["processes"] = {{"planner_exit", processes.planner_status},
                    {"planner_restarts", processes.planner_restarts},
                    {"agent_exits", processes.agent_statuses},
                    {"interrupted", processes.interrupted},
                    {"timed_out", processes.timed_out},
                    {"wall_seconds", processes.wall_seconds},
                    {"planner_max_rss_mib", processes.planner_max_rss_mib},
                    {"agent_max_rss_mib", processes.agent_max_rss_mib},
                    {"planner_cpu_s", processes.planner_cpu_s},
                    {"agent_cpu_s", processes.agent_cpu_s},
                    {"planner_cpu_ms_per_decision",
                     m.steps > 0 ? 1e3 * processes.planner_cpu_s / m.steps : 0.0}};
  WriteJsonFile(OutputPath(args.out_dir, "metrics.json"), j);
  DrawFleetMap(results, world, Caption(world, args, m)).Save(OutputPath(args.out_dir, "map.svg"));
  spdlog::info("sim: {} ({}): coverage {:.2f} %, {} sensing operations, {:.1f} m, overlap {:.2f}, "
               "wall error {:.1f} cm, {:.1f} s",
               m.outcome, m.reason, 100.0 * m.coverage, m.sensing_operations, m.distance_m,
               m.overlap, 100.0 * m.wall_error_m, processes.wall_seconds);
  spdlog::info("sim: wrote {}, map.svg (logs in logs/)", OutputPath(args.out_dir, "metrics.json"));
  return {m.outcome == "OK" && processes.planner_status == 0 ? 0 : 1, std::move(j),
          std::move(results.planner)};
}

}  // namespace fleetmap::cli
