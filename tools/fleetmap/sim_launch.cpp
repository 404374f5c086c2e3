#include "tools/fleetmap/sim_launch.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "shared/common/errors.hpp"
#include "shared/dds/endpoints.hpp"
#include "shared/world/reachable_space.hpp"
#include "tools/fleetmap/child_process.hpp"
#include "tools/fleetmap/dds_setup.hpp"

namespace fleetmap::cli {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

std::string Num(double v) { return std::to_string(v); }

std::string LogPath(const SimArgs& a, const std::string& name) {
  return (fs::path(a.out_dir) / "logs" / (name + ".log")).string();
}

std::string SecurityLogPath(const SimArgs& a, const std::string& name) {
  return (fs::path(a.out_dir) / "logs" / (name + ".security.log")).string();
}

// The keystore by --security, else $FLEETMAP_DDS_SECURITY (resolved once for every process).
std::string Keystore(const SimArgs& a) {
  return FleetSecurityOptions(a.security, std::string(dds::kObserverIdentity), "").keystore;
}

void AddSecurity(const SimArgs& a, const std::string& name, std::vector<std::string>& argv) {
  const std::string keystore = Keystore(a);
  if (keystore.empty()) return;
  argv.insert(argv.end(), {"--security", keystore, "--security-log", SecurityLogPath(a, name)});
}

dds::ParticipantOptions MonitorOptions(const SimArgs& a) {
  auto options = FleetParticipantOptions(*a.domain, a.profiles, "");
  options.security = FleetSecurityOptions(Keystore(a), std::string(dds::kObserverIdentity),
                                          SecurityLogPath(a, "sim"));
  return options;
}

// A planner started again after a crash talks UDP on loopback only (with the default profiles):
// twice on clean-clone CI runs, after the planner's SIGKILL one or two agents never exchanged a
// sample with the new planner process, not even from new participants of their own, and one of
// them logged Fast DDS "RTPS_TRANSPORT_SHM Error ... open_and_lock_file failed": shared-memory
// ports of the dead process. UDP sockets carry nothing over from it.
std::vector<std::string> PlannerArgv(const SimArgs& a, const std::string& program,
                                     bool restarted) {
  std::vector<std::string> argv = {program, "--domain", std::to_string(*a.domain), "--robots",
                                   std::to_string(a.robots), "--out", a.out_dir, "--seed",
                                   std::to_string(a.seed), "--strategy", a.strategy,
                                   "--max-steps", std::to_string(a.max_steps)};
  if (!a.config_path.empty()) argv.insert(argv.end(), {"--config", a.config_path});
  if (!a.profiles.empty()) argv.insert(argv.end(), {"--profiles", a.profiles});
  if (restarted && a.profiles.empty())
    argv.insert(argv.end(), {"--participant-profile", std::string(dds::kLoopbackUdpOnlyProfile)});
  argv.insert(argv.end(), {"--journal", JournalPath(a), "--snapshot-every",
                           std::to_string(a.snapshot_every)});
  AddSecurity(a, "central_planner", argv);
  return argv;
}

std::vector<std::string> AgentArgv(const SimArgs& a, const std::string& program,
                                   std::size_t id, const geometry::Pose2& start) {
  std::vector<std::string> argv = {
      program, "--robot-id", std::to_string(id), "--world", a.world_path,
      "--start", Num(start.x) + "," + Num(start.y) + "," + Num(start.theta),
      "--domain", std::to_string(*a.domain), "--seed", std::to_string(a.seed),
      "--time-scale", Num(a.time_scale), "--speed", Num(a.speed), "--out", a.out_dir,
      "--odometry-noise-scale", Num(a.odometry_noise_scale)};
  if (a.no_matching) argv.push_back("--no-matching");
  if (a.no_odometry_noise) argv.push_back("--no-odometry-noise");
  if (!a.config_path.empty()) argv.insert(argv.end(), {"--config", a.config_path});
  if (!a.profiles.empty()) argv.insert(argv.end(), {"--profiles", a.profiles});
  AddSecurity(a, "robot_agent_" + std::to_string(id), argv);
  return argv;
}


// Progress lines from the planner's status topic, at most one a second or on a state change.
class ProgressMonitor {
 public:
  ProgressMonitor(const SimArgs& a, double reachable_area)
      : reachable_area_(reachable_area),
        participant_(MonitorOptions(a)),
        status_(participant_, dds::kStatusTopic) {}

  void Poll() {
    while (auto s = status_.Take()) {
      if (!s->Ok()) continue;
      const messages::PlannerStatus& st = s->value;
      const bool changed = st.state != last_.state;
      last_ = st;
      if (changed || Clock::now() - last_print_ > std::chrono::seconds(1)) Print();
    }
  }

 private:
  void Print() {
    last_print_ = Clock::now();
    const double coverage = reachable_area_ > 0.0 ? last_.explored_area_m2 / reachable_area_ : 0;
    spdlog::info("sim: explored {:6.1f} m2 (~{:5.1f} % of the reachable space), {:3d} free edges, "
                 "{:4d} regions, moving robot {}, rejected {}, distance [{}] m",
                 last_.explored_area_m2, 100.0 * std::min(coverage, 1.0), last_.free_edges_left,
                 last_.regions_integrated, last_.moving_robot,
                 last_.rejects.non_finite + last_.rejects.not_simple +
                     last_.rejects.label_mismatch + last_.rejects.unknown_robot +
                     last_.rejects.stale_sequence + last_.rejects.too_large,
                 Distances());
  }

  // Per-robot odometry distance, "id:metres" by robot id.
  std::string Distances() const {
    std::string out;
    for (const messages::RobotProgress& r : last_.robots)
      out += fmt::format("{}{}:{:.1f}", out.empty() ? "" : " ", r.robot_id, r.odometry_distance_m);
    return out;
  }

  double reachable_area_;
  dds::Participant participant_;
  dds::Reader<messages::PlannerStatus> status_;
  messages::PlannerStatus last_;
  Clock::time_point last_print_{};
};

// Fast DDS' shared-memory segments of processes that died without closing them (SIGKILL, a
// crash) stay in /dev/shm; `fastdds shm clean` (Debian's fastdds tools) removes those no
// living process holds. Run before the processes start and after they ended (issue 5, part 6).
void CleanSharedMemory(const SimArgs& a) {
  std::string tool;
  try {
    tool = FindProgram("fastdds", "");
  } catch (const ConfigError&) {
    spdlog::debug("sim: no fastdds tool found; /dev/shm left as it is");
    return;
  }
  ChildProcess clean("fastdds shm clean", {tool, "shm", "clean"}, LogPath(a, "fastdds_shm_clean"));
  if (!clean.WaitFor(std::chrono::seconds(20))) clean.Stop(std::chrono::seconds(1));
}

// Ended by a signal it did not ask for (SIGKILL, a crash): 128 + signal, but not SIGINT/SIGTERM.
bool Crashed(int status) {
  return status > 128 && status != 128 + SIGINT && status != 128 + SIGTERM;
}

// Peak memory over the planner's processes, CPU time summed.
void AddUsage(const ChildProcess& planner, SimProcesses& out) {
  out.planner_max_rss_mib = std::max(out.planner_max_rss_mib, planner.MaxRssMiB().value_or(0.0));
  out.planner_cpu_s += planner.CpuSeconds().value_or(0.0);
}

}  // namespace

std::vector<geometry::Pose2> SimStartPoses(const world::World& world, std::size_t robots,
                                           std::uint64_t seed) {
  std::vector<geometry::Pose2> out(world.start_poses.begin(),
                                   world.start_poses.begin() +
                                       std::min(robots, world.start_poses.size()));
  if (out.size() < robots) {
    out = world::PickStartPoses(world, robots, kSimRobotRadiusM, seed);
    if (out.size() < robots)
      throw ConfigError("--robots " + std::to_string(robots) + ": the world has room for only " +
                        std::to_string(out.size()) + " separated start poses");
  }
  return out;
}

SimRun RunAndScore(const SimArgs& args, const world::World& world, const std::atomic<bool>& stop) {
  fs::create_directories(fs::path(args.out_dir) / "logs");
  const std::vector<geometry::Pose2> starts = SimStartPoses(world, args.robots, args.seed);
  const geometry::MultiPolygon reachable =
      world::ReachableFreeSpace(world, starts, kSimRobotRadiusM);
  SimRun run;
  run.processes = LaunchAndSupervise(args, starts, geometry::Area(reachable), stop);
  run.score = ScoreSim(args, world, reachable, run.processes);
  return run;
}

std::string JournalPath(const SimArgs& args) {
  return (fs::path(args.out_dir) / "planner.journal").string();
}

SimProcesses LaunchAndSupervise(const SimArgs& args, const std::vector<geometry::Pose2>& starts,
                                double reachable_area_m2, const std::atomic<bool>& stop) {
  const std::string planner_bin = FindProgram("central_planner", args.planner_bin);
  const std::string agent_bin = FindProgram("robot_agent", args.agent_bin);
  const auto started = Clock::now();
  SimProcesses out;
  auto monitor = std::make_unique<ProgressMonitor>(args, reachable_area_m2);
  CleanSharedMemory(args);
  fs::remove(JournalPath(args));  // a new run; a restarted planner resumes from it
  fs::remove(JournalPath(args) + ".snapshot");
  auto planner = std::make_unique<ChildProcess>(
      "central_planner", PlannerArgv(args, planner_bin, false), LogPath(args, "central_planner"));
  std::vector<std::unique_ptr<ChildProcess>> agents;
  for (std::size_t id = 1; id <= starts.size(); ++id)
    agents.push_back(std::make_unique<ChildProcess>(
        "robot_agent " + std::to_string(id), AgentArgv(args, agent_bin, id, starts[id - 1]),
        LogPath(args, "robot_agent_" + std::to_string(id))));
  std::vector<bool> warned(agents.size(), false);
  for (;;) {
    if (const auto ended = planner->Poll()) {
      if (!Crashed(*ended) || out.interrupted || out.timed_out ||
          out.planner_restarts >= args.planner_restarts)
        break;
      ++out.planner_restarts;
      AddUsage(*planner, out);
      spdlog::warn("sim: central_planner ended with status {}; restarting it from its journal "
                   "(restart {} of at most {})",
                   *ended, out.planner_restarts, args.planner_restarts);
      planner = std::make_unique<ChildProcess>("central_planner",
                                               PlannerArgv(args, planner_bin, true),
                                               LogPath(args, "central_planner"));
    }
    monitor->Poll();
    if (stop.load() && !out.interrupted) {
      out.interrupted = true;
      spdlog::warn("sim: interrupted; stopping the planner (it stops the robots)");
      planner->Signal(SIGINT);
    }
    if (!out.timed_out && Clock::now() - started > std::chrono::seconds(args.timeout_s)) {
      out.timed_out = true;
      spdlog::warn("sim: --timeout {} s reached; stopping the planner", args.timeout_s);
      planner->Signal(SIGINT);
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto s = agents[i]->Poll();
      if (!s || *s == 0 || warned[i]) continue;
      warned[i] = true;
      spdlog::warn("sim: {} ended early with status {} (see logs/)", agents[i]->name(), *s);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  monitor->Poll();
  out.planner_status = *planner->Poll();
  // The planner sent GOAL_STOP to every robot; one common deadline for all to end. A planner
  // that failed at set-up sent nothing: stop the agents at once.
  const auto deadline = Clock::now() + std::chrono::seconds(out.planner_status == 2 ? 0 : 15);
  for (auto& a : agents) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    auto s = a->WaitFor(std::max(left, std::chrono::milliseconds(0)));
    out.agent_statuses.push_back(s ? *s : a->Stop(std::chrono::seconds(3)));
    out.agent_max_rss_mib.push_back(a->MaxRssMiB().value_or(0.0));
    out.agent_cpu_s.push_back(a->CpuSeconds().value_or(0.0));
  }
  AddUsage(*planner, out);
  monitor.reset();  // its participant's segments go with it
  CleanSharedMemory(args);
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return out;
}

}  // namespace fleetmap::cli
