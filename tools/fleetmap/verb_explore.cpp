// `fleetmap explore`: one simulated robot runs the paper's EXPLORATION(R, W) loop in process,
// deterministically for a seed (issue 3, sections 4 and 6; ARCHITECTURE.md "Command-line and
// output contract"). Logs a progress line per step (step, coverage, free edges left) and writes
// DIR/metrics.json, DIR/map.json and DIR/map.svg (the paper's figure style). Exit 0 on OK,
// 1 on NOK, 2 on bad input. SIGINT stops the loop after the current step; the outputs are
// still written (outcome NOK, reason "interrupted").
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include "shared/common/errors.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/exploration/exploration_figure.hpp"
#include "shared/exploration/exploration_json.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/world/load_world.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {
namespace {

struct ExploreArgs {
  std::string world_path;
  std::string out_dir;
  std::uint64_t seed = 1;
  std::string strategy = "paper";
  std::string config_path;
  std::size_t max_steps = 400;
  double edge_change_m = 0.0;
  bool no_matching = false;
  bool no_odometry_noise = false;
  double odometry_noise_scale = 1.0;
};

std::atomic<bool> g_stop{false};

extern "C" void OnSigint(int) { g_stop.store(true); }

// The command line's names (issue 3) to the planner's strategies.
planner::Strategy ParseStrategyFlag(const std::string& name) {
  if (name == "paper" || name == "paper-glimpse") return planner::Strategy::kPaperGlimpse;
  if (name == "paper-predicted") return planner::Strategy::kPaperPredicted;
  if (name == "nearest-frontier") return planner::Strategy::kNearestFrontier;
  if (name == "gain-distance") return planner::Strategy::kGainMinusDistance;
  throw ConfigError("--strategy '" + name +
                    "': expected paper, paper-predicted, nearest-frontier or gain-distance");
}
std::string OutPath(const ExploreArgs& args, const char* name) {
  return (std::filesystem::path(args.out_dir) / name).string();
}
std::string Number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::vector<std::string> Caption(const world::World& world, const ExploreArgs& args,
                                 const exploration::RunMetrics& m) {
  return {"world: " + world.name + ", strategy " + args.strategy + ", seed " +
              std::to_string(args.seed),
          "outcome " + m.outcome + " (" + m.reason + ")",
          "coverage " + Number(100.0 * m.coverage, 1) + " %, " + std::to_string(m.steps) +
              " steps, " + std::to_string(m.sensing_operations) + " sensing operations, " +
              Number(m.distance_m, 1) + " m",
          "wall error " + Number(100.0 * m.wall_error_m, 1) + " cm, localisation error " +
              Number(100.0 * m.localization_error_m, 1) + " cm, map IoU " +
              Number(m.map_iou, 3)};
}

int RunExplore(const ExploreArgs& args) {
  exploration::ExplorationOptions options;
  options.strategy = ParseStrategyFlag(args.strategy);
  options.seed = args.seed;
  if (args.max_steps == 0) throw ConfigError("--max-steps must be >= 1");
  options.max_steps = args.max_steps;
  if (!(args.edge_change_m >= 0.0 && std::isfinite(args.edge_change_m)))
    throw ConfigError("--edge-change must be >= 0 (metres; 0: off)");
  options.edge_change_m = args.edge_change_m;
  options.matching_enabled = !args.no_matching;
  options.odometry_noise = !args.no_odometry_noise;
  options.odometry_noise_scale = args.odometry_noise_scale;
  options.stop_flag = &g_stop;
  const config::SensorConfig sensors =
      args.config_path.empty() ? config::SensorConfig{} : config::LoadSensorConfig(args.config_path);
  exploration::ApplyRobotBody(sensors.robot, options);
  world::World world = world::LoadWorld(args.world_path);
  if (world.name.empty()) world.name = std::filesystem::path(args.world_path).stem().string();
  PrepareOutputDir(args.out_dir);

  const auto start = std::chrono::steady_clock::now();
  exploration::ExplorationRun run(world, sensors, options);
  g_stop.store(false);
  const auto previous = std::signal(SIGINT, OnSigint);
  run.Run([](const exploration::StepRecord& s) {
    spdlog::info("explore: step {:4d}  coverage {:6.2f} %  free edges {:3d}  distance {:7.1f} m  "
                 "sensing {:4d}  decision {:6.1f} ms  {}",
                 s.step, 100.0 * s.coverage, s.free_edges, s.distance_m, s.sensing_operations,
                 s.decision_ms, s.selection);
  });
  std::signal(SIGINT, previous);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const exploration::RunMetrics metrics = exploration::ComputeMetrics(run);
  nlohmann::json metrics_json = exploration::MetricsToJson(metrics);
  metrics_json["world"] = world.name;
  metrics_json["strategy"] = args.strategy;
  metrics_json["seed"] = args.seed;
  WriteJsonFile(OutPath(args, "metrics.json"), metrics_json);
  WriteJsonFile(OutPath(args, "map.json"), exploration::MapToJson(run));
  exploration::DrawExploration(run, Caption(run.world(), args, metrics))
      .Save(OutPath(args, "map.svg"));
  spdlog::info("explore: {} ({}): coverage {:.2f} %, {} steps, {} sensing operations, {:.1f} m, "
               "wall error {:.1f} cm, {:.1f} s",
               metrics.outcome, metrics.reason, 100.0 * metrics.coverage, metrics.steps,
               metrics.sensing_operations, metrics.distance_m, 100.0 * metrics.wall_error_m,
               seconds);
  spdlog::info("explore: wrote {}, map.json, map.svg", OutPath(args, "metrics.json"));
  return run.outcome() == exploration::Outcome::kOk ? 0 : 1;
}

}  // namespace

void AddExploreVerb(CLI::App& app, VerbRunner& run) {
  auto args = std::make_shared<ExploreArgs>();
  auto* cmd = app.add_subcommand(
      "explore", "Explore a world with one simulated robot (metrics.json, map.json, map.svg)");
  cmd->add_option("--world", args->world_path, "world file (.yaml, .world/.sdf, .json)")->required();
  cmd->add_option("--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--seed", args->seed, "seed of every random stream")->capture_default_str();
  cmd->add_option("--strategy", args->strategy,
                  "paper (glimpse), paper-predicted, nearest-frontier or gain-distance")
      ->capture_default_str();
  cmd->add_option("--config", args->config_path, "sensor configuration YAML");
  cmd->add_option("--edge-change", args->edge_change_m,
                  "a visit counts toward giving up a free edge only while its length stays "
                  "within this (metres; 0: every visit counts)")
      ->capture_default_str();
  cmd->add_option("--max-steps", args->max_steps, "EXPLORATION iterations before NOK")
      ->capture_default_str();
  cmd->add_flag("--no-matching", args->no_matching, "turn scan matching off");
  cmd->add_flag("--no-odometry-noise", args->no_odometry_noise, "perfect odometry");
  cmd->add_option("--odometry-noise-scale", args->odometry_noise_scale,
                  "multiplies the configuration's odometry variances")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([&run, args] { run = [args] { return RunExplore(*args); }; });
}

}  // namespace fleetmap::cli
