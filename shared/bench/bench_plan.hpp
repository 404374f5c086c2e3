#pragma once
// The run list of `fleetmap bench` (issue 3, section 5): strategies x worlds x seeds x sensor
// set-ups, all driven by the same in-process exploration harness (shared/exploration). The
// sensor set-ups answer the paper's question 3 (section 5, "how do plans depend on the
// sensor"): each sensor file can be repeated with its laser's field of view and maximum range
// overridden, from the paper's 180-degree 8 m SICK laser to a 360-degree unlimited sensor.
// Errors in the request are fleetmap::ConfigError naming the flag and the value.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "central_planner/core/strategies.hpp"

namespace fleetmap::bench {

// One sensor set-up: a sensor YAML (empty: the built-in defaults) and optional overrides of the
// laser's field of view and maximum range (0 keeps the file's value).
struct SensorVariant {
  std::string path;
  double fov_deg = 0.0;
  double range_m = 0.0;
  // "default", "omni_unlimited_fov270", "default_fov360_r16" (file stem plus the overrides).
  std::string Label() const;
};

// What the command line asks for; PlanRuns checks it and expands it into runs.
struct BenchRequest {
  std::vector<std::string> worlds;  // world files or directories of world files
  std::vector<std::string> strategies = {"paper", "nearest-frontier"};
  std::vector<std::uint64_t> seeds = {1};
  std::vector<std::string> sensors;  // sensor YAML files; empty: built-in defaults
  std::vector<double> fovs_deg;      // field-of-view overrides; empty: each file's own
  std::vector<double> ranges_m;      // maximum-range overrides; empty: each file's own
  bool matching = true;
  bool odometry_noise = true;
  double odometry_noise_scale = 1.0;
  std::size_t max_steps = 400;
  // Wall-clock budget per run in seconds (0: none); a run over it stops after its current
  // step, NOK. A budget of the harness, not part of the paper's loop.
  double max_seconds = 0.0;
  double edge_change_m = 0.0;  // ExplorationOptions::edge_change_m
  // Fleet sizes (issue 4, section 6): each run becomes a `fleetmap sim` with that many
  // robot_agent processes and a central_planner over DDS, instead of the in-process loop.
  // Empty: in-process runs of one robot.
  std::vector<std::size_t> robots;
};

// The strategies a multi-robot run (`fleetmap sim`) can use: the planner service has no
// glimpse mode (the robots' glimpses would be the paper's single-robot step 2).
bool FleetStrategy(const std::string& name);

// One exploration run of the benchmark.
struct RunSpec {
  std::string world_path;
  std::string world_name;  // the file's stem
  std::string strategy;    // the command-line name, e.g. "paper"
  planner::Strategy planner_strategy = planner::Strategy::kPaperGlimpse;
  std::uint64_t seed = 1;
  SensorVariant sensor;
  bool matching = true;
  bool odometry_noise = true;
  double odometry_noise_scale = 1.0;
  std::size_t max_steps = 400;
  // Wall-clock budget per run in seconds (0: none); a run over it stops after its current
  // step, NOK. A budget of the harness, not part of the paper's loop.
  double max_seconds = 0.0;
  double edge_change_m = 0.0;  // ExplorationOptions::edge_change_m
  // "<world>_<strategy>_<seed>", plus "_<sensor label>" when the plan has several sensors,
  // and "_k<robots>" for a fleet run: the run's folder under DIR/runs/.
  std::string id;
  // 0: one robot in-process (shared/exploration); K >= 1: `fleetmap sim` with K agents.
  std::size_t robots = 0;
  // What the reports group by: the strategy, with ", K robots" for a fleet run.
  std::string Label() const;
};

// The command-line names of `fleetmap explore` (paper, paper-glimpse, paper-predicted,
// nearest-frontier, gain-distance) to the planner's strategies; ConfigError otherwise.
planner::Strategy StrategyFromName(const std::string& name);

// Files and directories to world files: a directory gives its *.world, *.sdf, *.yaml and
// *.json files (not recursive), sorted by name; a missing path or an empty directory is a
// ConfigError naming it.
std::vector<std::string> ExpandWorldPaths(const std::vector<std::string>& paths);

// The sensor set-ups: every file (or the defaults) x every field of view x every range.
std::vector<SensorVariant> SensorVariants(const BenchRequest& request);

// Checks the request (names the flag at fault) and lists its runs, worlds outermost, then
// sensors, strategies, seeds and fleet sizes.
std::vector<RunSpec> PlanRuns(const BenchRequest& request);

}  // namespace fleetmap::bench
