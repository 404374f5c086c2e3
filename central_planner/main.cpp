// central_planner: the fleet's central planner process (issue 4, section 1; paper section 4).
// Thin: parses flags, loads the sensor configuration (the planner's sensor model), starts the
// DDS node around the planner service, runs to the outcome, writes DIR/map.json and
// DIR/planner.json. Exit 0 on OK, 1 on NOK, 2 on bad input or set-up error. SIGINT/SIGTERM end
// the run NOK ("interrupted"), still sending GOAL_STOP and writing the outputs. With --journal
// FILE every change is journaled before it is published, and a planner started on an existing
// journal resumes the run it holds (issue 5, section 2).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <stdexcept>

#include "central_planner/core/strategies.hpp"
#include "central_planner/node/planner_node.hpp"
#include "central_planner/node/planner_report.hpp"
#include "central_planner/node/planner_snapshot.hpp"
#include "shared/common/errors.hpp"
#include "shared/common/logging.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/exploration/exploration_json.hpp"
#include "shared/exploration/exploration_options.hpp"
#include "shared/exploration/sensor_model.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/program_flags.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) {
  g_stop.store(true);
}

struct Args {
  std::size_t robots = 1;
  std::string config;
  std::string strategy = "paper-predicted";
  std::uint64_t seed = 1;
  std::size_t max_steps = 1000;
  std::string out_dir;
  int move_timeout_s = 300;
  int start_timeout_s = 60;
  bool map_only = false;
  std::string journal;
  std::size_t snapshot_every = 500;
  fleetmap::cli::ProgramFlags common;
};

fleetmap::planner::Strategy StrategyFlag(const std::string& name) {
  if (name == "paper-predicted" || name == "paper")
    return fleetmap::planner::Strategy::kPaperPredicted;
  if (name == "nearest-frontier") return fleetmap::planner::Strategy::kNearestFrontier;
  if (name == "gain-distance") return fleetmap::planner::Strategy::kGainMinusDistance;
  throw fleetmap::ConfigError("--strategy '" + name +
                              "': expected paper-predicted, nearest-frontier or gain-distance "
                              "(the glimpse mode runs in `fleetmap explore` only)");
}

fleetmap::planner::PlannerServiceOptions ServiceOptions(const Args& args) {
  const fleetmap::config::SensorConfig sensors =
      args.config.empty() ? fleetmap::config::SensorConfig{}
                          : fleetmap::config::LoadSensorConfig(args.config);
  fleetmap::planner::PlannerServiceOptions o;
  o.exploration.strategy = StrategyFlag(args.strategy);
  o.exploration.seed = args.seed;
  o.exploration.max_steps = args.max_steps;
  fleetmap::exploration::ApplyRobotBody(sensors.robot, o.exploration);
  o.exploration.selection.select.sensor = fleetmap::exploration::PlannerSensorModel(sensors);
  o.exploration.selection.select.mode = fleetmap::planner::PerceptionMode::kPredicted;
  o.expected_robots = args.robots;
  o.map_only = args.map_only;
  return o;
}

// Restores the service from the snapshot beside the journal (if any) and the journal records
// of the generation after it; returns the writer that continues the journal. `resumed` tells
// whether there was anything to resume.
std::unique_ptr<fleetmap::planner::JournalWriter> ResumeJournal(
    const std::string& path, fleetmap::planner::PlannerService& service, bool& resumed) {
  namespace fp = fleetmap::planner;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<fp::Snapshot> snapshot = fp::ReadSnapshot(path + ".snapshot");
  const fp::JournalContents journal = fp::ReadJournal(path);
  if (!journal.problem.empty())
    spdlog::warn(
        "central_planner: journal {}: {} (a torn or corrupt tail: the records before "
        "it are kept)",
        path, journal.problem);
  const std::uint64_t next = snapshot ? snapshot->generation + 1 : 0;
  const bool journal_is_next = journal.valid_bytes > 0 && journal.generation == next;
  if (snapshot) {
    try {
      service.Restore(snapshot->state);
    } catch (const std::invalid_argument& e) {
      throw fleetmap::InputError(path + ".snapshot", std::string("inconsistent planner snapshot: ") +
                                                         e.what());
    }
  }
  if (journal_is_next) {
    for (const fp::JournalEvent& e : journal.events) service.Replay(e);
  } else if (journal.valid_bytes > 0 && !(snapshot && journal.generation == snapshot->generation)) {
    throw fleetmap::InputError(path, "journal generation " + std::to_string(journal.generation) +
                                         (snapshot ? " does not follow the snapshot's generation " +
                                                         std::to_string(snapshot->generation)
                                                   : " needs its snapshot " + path + ".snapshot"));
  }
  resumed = snapshot.has_value() || !journal.events.empty();
  if (resumed) {
    service.EndReplay();
    spdlog::info(
        "central_planner: resumed from journal {}: {}{} records, {} regions, {} "
        "decisions, {:.1f} m2 explored, in {:.0f} ms",
        path,
        snapshot ? "snapshot of generation " + std::to_string(snapshot->generation) + " + " : "",
        journal_is_next ? journal.events.size() : 0, service.regions_integrated(),
        service.decisions().size(), service.map().union_map().ExploredArea(),
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  return std::make_unique<fp::JournalWriter>(path, journal_is_next ? journal.valid_bytes : 0, next);
}

int Run(const Args& args) {
  fleetmap::SetupLogging(args.common.log_level);
  if (args.robots == 0) throw fleetmap::ConfigError("--robots must be >= 1");
  if (args.max_steps == 0) throw fleetmap::ConfigError("--max-steps must be >= 1");
  if (!args.out_dir.empty()) fleetmap::cli::PrepareOutputDir(args.out_dir);
  fleetmap::planner::PlannerService service(ServiceOptions(args));
  fleetmap::planner::SampleValidator validator;
  std::unique_ptr<fleetmap::planner::JournalWriter> journal;
  bool resumed = false;
  if (!args.journal.empty()) journal = ResumeJournal(args.journal, service, resumed);
  fleetmap::planner::PlannerNodeOptions node_options;
  node_options.journal = journal.get();
  if (journal) node_options.snapshot_path = args.journal + ".snapshot";
  node_options.snapshot_every = args.snapshot_every;
  node_options.participant = args.common.Participant(std::string(fleetmap::dds::kPlannerIdentity));
  node_options.move_timeout = std::chrono::seconds(args.move_timeout_s);
  node_options.start_timeout = std::chrono::seconds(args.start_timeout_s);
  node_options.stop = &g_stop;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  fleetmap::planner::PlannerNode node(service, validator, node_options);
  if (resumed) node.ResumeFromJournal();
  if (node_options.participant.security.Enabled()) {
    spdlog::info("central_planner: DDS-Security on (keystore {}, identity planner)",
                 node_options.participant.security.keystore);
  }
  spdlog::info("central_planner: domain {}, waiting for {} robot(s), strategy {}",
               args.common.domain, args.robots, args.strategy);
  const auto outcome = node.Run([](const fleetmap::messages::PlannerStatus& s) {
    spdlog::info("central_planner: explored {:.1f} m2, {} free edges, {} regions, moving robot {}",
                 s.explored_area_m2, s.free_edges_left, s.regions_integrated, s.moving_robot);
  });
  spdlog::info("central_planner: {} ({}), {} decisions, {} regions, {} samples rejected",
               fleetmap::exploration::ToString(outcome), service.reason(),
               service.decisions().size(), service.regions_integrated(), node.counters().rejected);
  if (!args.out_dir.empty()) {
    using fleetmap::cli::OutputPath;
    fleetmap::cli::WriteJsonFile(OutputPath(args.out_dir, "map.json"),
                                 fleetmap::exploration::MapToJson(service.map()));
    fleetmap::cli::WriteJsonFile(
        OutputPath(args.out_dir, "planner.json"),
        fleetmap::planner::PlannerReportJson(service, node.counters(), node.Rejects()));
    fleetmap::cli::WriteJsonFile(OutputPath(args.out_dir, "regions.json"),
                                 fleetmap::planner::RegionsJson(service));
    spdlog::info("central_planner: wrote {}/map.json, planner.json, regions.json", args.out_dir);
  }
  return outcome == fleetmap::exploration::Outcome::kOk ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"central_planner: the fleet's central planner (paper section 4) over Fast DDS"};
  Args args;
  app.add_option("--robots", args.robots, "robots to wait for before the first decision")
      ->capture_default_str();
  app.add_option("--config", args.config, "sensor configuration YAML (the planner's sensor model)");
  app.add_option("--strategy", args.strategy, "paper-predicted, nearest-frontier or gain-distance")
      ->capture_default_str();
  app.add_option("--seed", args.seed, "seed of the planner's random stream")->capture_default_str();
  app.add_option("--max-steps", args.max_steps, "decisions before NOK")->capture_default_str();
  app.add_option("--out", args.out_dir, "output directory for map.json and planner.json");
  app.add_flag("--map-only", args.map_only,
               "integrate and publish the map, never assign goals (robots that drive "
               "themselves, e.g. robot_agent --backend replay); OK once every robot is done");
  app.add_option("--journal", args.journal,
                 "append-only journal of the run (created if missing); a planner started on an "
                 "existing one resumes the run it holds");
  app.add_option("--snapshot-every", args.snapshot_every,
                 "journal records between snapshots (JOURNAL.snapshot; the journal is compacted)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--move-timeout", args.move_timeout_s, "seconds a move may take before NOK")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--start-timeout", args.start_timeout_s,
                 "seconds to wait for every robot's first region")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  fleetmap::cli::AddProgramFlags(app, args.common);
  return fleetmap::cli::RunProgram(app, argc, argv, "central_planner", [&] { return Run(args); });
}
