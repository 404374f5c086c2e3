// `fleetmap sim`: the multi-process simulation on one host (issue 4, section 3). Starts the
// central_planner and K robot_agent processes on a fresh DDS domain (loopback profile), shows
// progress from the planner's status topic (coverage, free edges left, which robot moves),
// stops every process cleanly at the end, on --timeout or on Ctrl-C, then scores the run
// against the ground truth and writes DIR/metrics.json, DIR/map.svg (coloured by robot, the
// paper's figures 16 and 17), beside the planner's map.json / regions.json / planner.json, the
// agents' agent_<id>.json and every process's log in DIR/logs/. Exit 0 on OK, 1 on NOK, 2 on bad
// input or when a process failed so that no result exists.
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/config/sim_scenario.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"
#include "tools/fleetmap/child_process.hpp"
#include "tools/fleetmap/dds_setup.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/sim_launch.hpp"
#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {
namespace {

std::atomic<bool> g_sim_stop{false};
extern "C" void OnSimSignal(int) { g_sim_stop.store(true); }

// The scenario file's values for every setting not given as a flag (flags win).
void ApplyScenario(const CLI::App& cmd, const std::string& path, SimArgs& args) {
  const config::SimScenario s = config::LoadSimScenario(path);
  const auto unset = [&cmd](const char* flag) { return cmd.count(flag) == 0; };
  if (unset("--world")) args.world_path = s.world;
  if (unset("--config") && !s.config.empty()) args.config_path = s.config;
  if (unset("--security") && !s.security.empty()) args.security = s.security;
  if (unset("--robots") && s.robots) args.robots = *s.robots;
  if (unset("--seed") && s.seed) args.seed = *s.seed;
  if (unset("--strategy") && s.strategy) args.strategy = *s.strategy;
  if (unset("--time-scale") && s.time_scale) args.time_scale = *s.time_scale;
  if (unset("--speed") && s.speed) args.speed = *s.speed;
  if (unset("--odometry-noise-scale") && s.odometry_noise_scale)
    args.odometry_noise_scale = *s.odometry_noise_scale;
  if (unset("--no-odometry-noise") && s.odometry_noise) args.no_odometry_noise = !*s.odometry_noise;
  if (unset("--no-matching") && s.matching) args.no_matching = !*s.matching;
  if (unset("--max-steps") && s.max_steps) args.max_steps = *s.max_steps;
  if (unset("--timeout") && s.timeout_s) args.timeout_s = *s.timeout_s;
}

int RunSim(SimArgs args) {
  if (args.world_path.empty()) throw ConfigError("--world FILE or --scenario FILE is required");
  if (args.robots == 0 || args.robots > 64) throw ConfigError("--robots must be in 1..64");
  world::World world = world::LoadWorld(args.world_path);
  if (world.name.empty()) world.name = std::filesystem::path(args.world_path).stem().string();
  args.world_path = std::filesystem::absolute(args.world_path).string();
  if (!args.domain) {
    const std::vector<std::uint32_t> candidates = FreshDomainCandidates();
    args.domain = candidates[PickFreeDomain(candidates)];
  }
  if (*args.domain > kMaxDomainId)
    throw ConfigError("--domain " + std::to_string(*args.domain) + ": must be <= " +
                      std::to_string(kMaxDomainId));
  PrepareOutputDir(args.out_dir);
  spdlog::info("sim: {} with {} robots on DDS domain {} (time scale {}), outputs in {}",
               world.name, args.robots, *args.domain, args.time_scale, args.out_dir);
  g_sim_stop.store(false);
  const auto previous_int = std::signal(SIGINT, OnSimSignal);
  const auto previous_term = std::signal(SIGTERM, OnSimSignal);
  const SimRun run = RunAndScore(args, world, g_sim_stop);
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  return run.score.exit_status;
}

}  // namespace

void AddSimVerb(CLI::App& app, VerbRunner& run) {
  auto args = std::make_shared<SimArgs>();
  auto* cmd = app.add_subcommand(
      "sim", "Multi-robot simulation: central_planner + K robot_agent processes over DDS");
  cmd->add_option("--world", args->world_path, "world file (.yaml, .world/.sdf, .json)");
  auto scenario = std::make_shared<std::string>();
  cmd->add_option("--scenario", *scenario,
                  "scenario YAML (world, robots, seed, config, ...; flags given win)");
  cmd->add_option("--robots", args->robots, "number of robot agents")->capture_default_str();
  cmd->add_option("--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--seed", args->seed, "seed of the planner and the simulated sensors")
      ->capture_default_str();
  cmd->add_option("--domain", args->domain,
                  "DDS domain id (default: a fresh unused one whose ports lie outside Linux's "
                  "ephemeral port range, e.g. 1..100, 215..231)");
  cmd->add_option("--config", args->config_path, "sensor configuration YAML");
  cmd->add_option("--strategy", args->strategy,
                  "paper-predicted, nearest-frontier or gain-distance")->capture_default_str();
  cmd->add_option("--time-scale", args->time_scale, "robot seconds per wall-clock second")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--speed", args->speed, "robot cruise speed, m/s")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-matching", args->no_matching, "turn scan matching off");
  cmd->add_flag("--no-odometry-noise", args->no_odometry_noise, "perfect odometry");
  cmd->add_option("--odometry-noise-scale", args->odometry_noise_scale,
                  "multiplies the configuration's odometry variances")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-steps", args->max_steps, "planner decisions before NOK")
      ->capture_default_str();
  cmd->add_option("--timeout", args->timeout_s, "wall-clock seconds before the run is stopped")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--profiles", args->profiles, "Fast DDS XML profile file");
  cmd->add_option("--security", args->security,
                  "DDS-Security keystore directory (scripts/make-keystore.sh; default "
                  "$FLEETMAP_DDS_SECURITY): every process runs secure, security logs in "
                  "DIR/logs/*.security.log");
  cmd->add_option("--planner-bin", args->planner_bin, "path of the central_planner program");
  cmd->add_option("--agent-bin", args->agent_bin, "path of the robot_agent program");
  cmd->add_option("--planner-restarts", args->planner_restarts,
                  "times a crashed planner is started again on its journal")
      ->capture_default_str();
  cmd->add_option("--snapshot-every", args->snapshot_every,
                  "journal records between the planner's snapshots")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->callback([&run, args, scenario, cmd] {
    run = [args, scenario, cmd] {
      if (!scenario->empty()) ApplyScenario(*cmd, *scenario, *args);
      return RunSim(*args);
    };
  });
}

}  // namespace fleetmap::cli
