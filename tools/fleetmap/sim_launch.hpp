#pragma once
// The two halves of `fleetmap sim` (verb_sim.cpp): launching and supervising the processes
// (the planner, then K agents with their start poses; progress from the planner's status
// topic; a clean stop at the end, on timeout or on the stop flag), and scoring what they wrote.
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shared/world/world.hpp"

namespace fleetmap::cli {

struct SimArgs {
  std::string world_path;
  std::size_t robots = 3;
  std::string out_dir;
  std::uint64_t seed = 1;
  std::optional<std::uint32_t> domain;
  std::string config_path;
  std::string strategy = "paper-predicted";
  double time_scale = 20.0;
  double speed = 0.5;
  bool no_matching = false;
  bool no_odometry_noise = false;
  double odometry_noise_scale = 1.0;
  std::size_t max_steps = 1000;
  int timeout_s = 1800;
  std::string profiles;
  // DDS-Security keystore (docs/security.md; else $FLEETMAP_DDS_SECURITY): the planner, the
  // agents and the progress monitor run secure with their own identities and log to
  // DIR/logs/<process>.security.log. Empty: off.
  std::string security;
  std::string planner_bin;
  std::string agent_bin;
  // A planner killed by a signal (not SIGINT/SIGTERM) is started again on its journal
  // (DIR/planner.journal) up to this many times (issue 5, section 2).
  std::size_t planner_restarts = 3;
  std::size_t snapshot_every = 500;  // central_planner --snapshot-every
};

struct SimProcesses {
  int planner_status = -1;            // exit status of central_planner
  std::vector<int> agent_statuses;    // exit status of robot_agent 1..K
  std::size_t planner_restarts = 0;   // planners started again on the journal
  double planner_max_rss_mib = 0.0;   // peak resident memory of each process
  std::vector<double> agent_max_rss_mib;
  double planner_cpu_s = 0.0;         // user + system CPU time of each process
  std::vector<double> agent_cpu_s;
  bool interrupted = false;
  bool timed_out = false;
  double wall_seconds = 0.0;
};

// The robot radius of the simulated fleet (metres): start poses and the reachable free space.
inline constexpr double kSimRobotRadiusM = 0.25;

// The world's own start poses, or (when it has fewer than `robots`) poses picked with `seed`;
// ConfigError when the world has no room for that many separated starts.
std::vector<geometry::Pose2> SimStartPoses(const world::World& world, std::size_t robots,
                                           std::uint64_t seed);

// DIR/planner.journal: the planner's journal of the run.
std::string JournalPath(const SimArgs& args);

// Starts the processes and returns when all have ended.
SimProcesses LaunchAndSupervise(const SimArgs& args, const std::vector<geometry::Pose2>& starts,
                                double reachable_area_m2, const std::atomic<bool>& stop);

// What ScoreSim made of a run: the verb's exit status, the metrics.json document it wrote and
// the planner's planner.json as read (both null when the run left no result: status 2).
struct SimScore {
  int exit_status = 2;
  nlohmann::json metrics;
  nlohmann::json planner;
};

// Reads the outputs, writes metrics.json and map.svg.
SimScore ScoreSim(const SimArgs& args, const world::World& world,
                  const geometry::MultiPolygon& reachable, const SimProcesses& processes);

// Both halves for a prepared `args` (domain set, output directory existing): DIR/logs, the
// start poses (SimStartPoses), the reachable free space, the processes, then the score.
struct SimRun {
  SimProcesses processes;
  SimScore score;
};
SimRun RunAndScore(const SimArgs& args, const world::World& world, const std::atomic<bool>& stop);

}  // namespace fleetmap::cli
