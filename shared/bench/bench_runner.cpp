#include "shared/bench/bench_runner.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "shared/bench/markdown_table.hpp"
#include "shared/common/errors.hpp"
#include "shared/exploration/exploration_figure.hpp"
#include "shared/exploration/exploration_json.hpp"
#include "shared/exploration/exploration_loop.hpp"

namespace fleetmap::bench {
namespace {

std::vector<std::string> Caption(const RunSpec& spec, const exploration::RunMetrics& m) {
  return {"world: " + spec.world_name + ", strategy " + spec.strategy + ", seed " +
              std::to_string(spec.seed) + ", sensor " + spec.sensor.Label(),
          "outcome " + m.outcome + " (" + m.reason + ")",
          "coverage " + Fixed(100.0 * m.coverage, 1) + " %, " +
              std::to_string(m.sensing_operations) + " sensing operations, " +
              Fixed(m.distance_m, 1) + " m",
          "wall error " + Fixed(100.0 * m.wall_error_m, 1) + " cm, localisation error " +
              Fixed(100.0 * m.localization_error_m, 1) + " cm, map IoU " + Fixed(m.map_iou, 3)};
}

void WriteRunFiles(const RunSpec& spec, const exploration::ExplorationRun& run,
                   const exploration::RunMetrics& metrics, const std::string& dir) {
  nlohmann::json j = exploration::MetricsToJson(metrics);
  j["world"] = spec.world_name;
  j["strategy"] = spec.strategy;
  j["seed"] = spec.seed;
  j["sensor"] = spec.sensor.Label();
  const std::string path = (std::filesystem::path(dir) / "metrics.json").string();
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw InputError(path, "cannot write file");
  exploration::DrawExploration(run, Caption(spec, metrics))
      .Save((std::filesystem::path(dir) / "map.svg").string());
}

void LogStep(const RunSpec& spec, const exploration::StepRecord& s) {
  spdlog::debug(
      "bench: {} step {}: coverage {:.2f} %, {} free edges, {:.1f} m, {} sensing ops, "
      "decision {:.1f} ms, {}",
      spec.id, s.step, 100.0 * s.coverage, s.free_edges, s.distance_m, s.sensing_operations,
      s.decision_ms, s.selection);
}

}  // namespace

config::SensorConfig LoadSensorVariant(const SensorVariant& variant) {
  config::SensorConfig s =
      variant.path.empty() ? config::SensorConfig{} : config::LoadSensorConfig(variant.path);
  if (variant.fov_deg > 0.0) {
    s.laser.field_of_view_rad = variant.fov_deg * std::numbers::pi / 180.0;
    s.laser.num_beams =
        variant.fov_deg >= 360.0 ? 360 : static_cast<std::size_t>(std::lround(variant.fov_deg)) + 1;
  }
  if (variant.range_m > 0.0) {
    if (!(variant.range_m > s.laser.range_min))
      throw ConfigError("--range-m: " + Fixed(variant.range_m, 3) +
                        " m is not above the laser's range_min");
    s.laser.range_max = variant.range_m;
    s.local_region.range_limit_m = 0.0;
  }
  return s;
}

std::vector<DecisionSample> DecisionSamples(const std::vector<exploration::StepRecord>& steps) {
  std::vector<DecisionSample> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!(steps[i].decision_ms > 0.0)) continue;
    const std::size_t before = i == 0 ? 0 : steps[i - 1].sensing_operations;
    out.push_back({before + 1, steps[i].decision_ms});
  }
  return out;
}

exploration::ExplorationOptions OptionsFor(const RunSpec& spec) {
  exploration::ExplorationOptions o;
  o.strategy = spec.planner_strategy;
  o.seed = spec.seed;
  o.max_steps = spec.max_steps;
  o.edge_change_m = spec.edge_change_m;
  o.matching_enabled = spec.matching;
  o.odometry_noise = spec.odometry_noise;
  o.odometry_noise_scale = spec.odometry_noise_scale;
  return o;
}

RunResult RunOne(const RunSpec& spec, const world::World& world,
                 const config::SensorConfig& sensors, const std::atomic<bool>* stop_now,
                 const std::string& run_dir) {
  RunResult result;
  result.spec = spec;
  result.fov_deg = sensors.laser.field_of_view_rad * 180.0 / std::numbers::pi;
  const double limit = sensors.local_region.range_limit_m;
  result.range_m = limit > 0.0 ? std::min(limit, sensors.laser.range_max) : sensors.laser.range_max;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::atomic<bool> stop{false};  // polled by the loop after every step
  exploration::ExplorationOptions options = OptionsFor(spec);
  exploration::ApplyRobotBody(sensors.robot, options);
  options.stop_flag = &stop;
  try {
    exploration::ExplorationRun run(world, sensors, options);
    while (run.outcome() == exploration::Outcome::kRunning) {
      result.timed_out = spec.max_seconds > 0.0 && elapsed() > spec.max_seconds;
      if (result.timed_out || (stop_now != nullptr && stop_now->load())) stop.store(true);
      run.Step();
      LogStep(spec, run.steps().back());
    }
    result.metrics = exploration::ComputeMetrics(run);
    if (result.timed_out)
      result.metrics.reason = "time budget of " + Fixed(spec.max_seconds, 0) + " s exceeded";
    result.decisions = DecisionSamples(run.steps());
    if (!run_dir.empty()) WriteRunFiles(spec, run, result.metrics, run_dir);
  } catch (const std::exception& e) {  // the run's own set-up or a failure inside it
    result.error = e.what();
    result.metrics.outcome = "ERROR";
    result.metrics.reason = e.what();
  }
  result.seconds = elapsed();
  return result;
}

}  // namespace fleetmap::bench
