#include "tools/fleetmap/fleet_bench_run.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "shared/bench/bench_load.hpp"
#include "tools/fleetmap/sim_launch.hpp"

namespace fleetmap::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

SimArgs ArgsFor(const bench::RunSpec& spec, std::uint32_t domain, const std::string& dir) {
  SimArgs a;
  a.world_path = fs::absolute(spec.world_path).string();
  a.robots = spec.robots;
  a.out_dir = dir;
  a.seed = spec.seed;
  a.domain = domain;
  a.config_path = spec.sensor.path;
  a.strategy = spec.strategy;
  a.no_matching = !spec.matching;
  a.no_odometry_noise = !spec.odometry_noise;
  a.odometry_noise_scale = spec.odometry_noise_scale;
  a.max_steps = spec.max_steps;
  if (spec.max_seconds > 0.0) a.timeout_s = static_cast<int>(std::ceil(spec.max_seconds));
  return a;
}

// The figures of ScoreSim's metrics document beyond the exploration metrics.
bench::FleetFigures FleetFrom(const json& metrics) {
  bench::FleetFigures f;
  const json latency = metrics.value("latency_ms", json::object());
  f.latency_ms_median = latency.value("median", 0.0);
  f.latency_ms_p99 = latency.value("p99", 0.0);
  const json p = metrics.value("processes", json::object());
  f.planner_cpu_ms_per_decision = p.value("planner_cpu_ms_per_decision", 0.0);
  f.planner_rss_mib = p.value("planner_max_rss_mib", 0.0);
  for (const double rss : p.value("agent_max_rss_mib", std::vector<double>{}))
    f.agent_rss_mib_max = std::max(f.agent_rss_mib_max, rss);
  return f;
}

// The planner's decisions (planner.json) as the bench's decision-time samples.
std::vector<bench::DecisionSample> DecisionsFrom(const json& planner) {
  std::vector<bench::DecisionSample> out;
  for (const json& d : planner.value("decisions", json::array()))
    out.push_back({d.value("regions", std::size_t{0}), d.value("decision_ms", 0.0)});
  return out;
}

}  // namespace

bench::RunResult RunFleet(const bench::RunSpec& spec, const world::World& world_in,
                          const config::SensorConfig& sensors, std::uint32_t domain,
                          const std::atomic<bool>& stop, const std::string& dir) {
  bench::RunResult result;
  result.spec = spec;
  result.fov_deg = sensors.laser.field_of_view_rad * 180.0 / std::numbers::pi;
  result.range_m = sensors.laser.range_max;
  try {
    const SimArgs args = ArgsFor(spec, domain, dir);
    world::World world = world_in;
    if (world.name.empty()) world.name = spec.world_name;
    const SimRun run = RunAndScore(args, world, stop);
    result.seconds = run.processes.wall_seconds;
    result.timed_out = run.processes.timed_out;
    if (run.score.exit_status == 2)
      throw std::runtime_error("the sim left no result (planner exit status " +
                               std::to_string(run.processes.planner_status) + ", logs in " + dir +
                               "/logs)");
    result.metrics = bench::MetricsFromJson(run.score.metrics);
    result.fleet = FleetFrom(run.score.metrics);
    result.decisions = DecisionsFrom(run.score.planner);
  } catch (const std::exception& e) {
    result.error = e.what();
    result.metrics.outcome = "ERROR";
    result.metrics.reason = e.what();
    spdlog::error("bench: {}: {}", spec.id, e.what());
  }
  return result;
}

}  // namespace fleetmap::cli
