// `fleetmap bench` (issue 3, section 5): strategies x worlds x seeds x sensor set-ups side by
// side on the in-process exploration loop, or with --robots K,... (issue 4, section 6) as
// `fleetmap sim` runs of K robot_agent processes and a central_planner over DDS, each on its
// own DDS domain (consecutive ids from a fresh one, dds_setup.hpp), with a fleet table. Writes
// DIR/runs.csv, DIR/runs.json, DIR/summary.md, DIR/coverage_vs_distance.svg,
// DIR/coverage_vs_sensing.svg, DIR/decision_ms_vs_regions.svg and .csv, the sensor-study plots when
// several sensor set-ups are given, and each run's metrics.json and map.svg in DIR/runs/<id>/. One
// progress line per run. The first Ctrl-C stops after the runs under way (what finished is
// written), a second one interrupts them; fleet runs' processes get the terminal's Ctrl-C
// themselves and stop at once (scored as interrupted).
// --report-from rebuilds the reports from earlier runs.json files without running.
// Exit 0 when every run ended OK, 1 otherwise, 2 on bad flags or input.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "shared/bench/bench_files.hpp"
#include "shared/bench/bench_plan.hpp"
#include "shared/bench/bench_summary.hpp"
#include "shared/common/errors.hpp"
#include "shared/world/load_world.hpp"
#include "tools/fleetmap/dds_setup.hpp"
#include "tools/fleetmap/fleet_bench_run.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {
namespace {

struct BenchArgs {
  bench::BenchRequest request;
  std::vector<std::string> report_from;  // runs.json files: rebuild the reports, run nothing
  std::string out_dir;
  std::size_t jobs = 1;
  std::size_t bin_width = 50;
};

std::atomic<bool> g_stop_after_run{false};
std::atomic<bool> g_stop_now{false};

extern "C" void OnBenchSigint(int) {
  if (g_stop_after_run.load()) g_stop_now.store(true);
  g_stop_after_run.store(true);
}

// The worlds and sensor set-ups of the plan, loaded once before any run (bad files fail here).
struct Inputs {
  std::map<std::string, world::World> worlds;
  std::map<std::string, config::SensorConfig> sensors;  // by label
};

Inputs LoadInputs(const std::vector<bench::RunSpec>& runs) {
  Inputs in;
  for (const bench::RunSpec& r : runs) {
    if (!in.worlds.contains(r.world_path))
      in.worlds.emplace(r.world_path, world::LoadWorld(r.world_path));
    if (!in.sensors.contains(r.sensor.Label()))
      in.sensors.emplace(r.sensor.Label(), bench::LoadSensorVariant(r.sensor));
  }
  return in;
}

void LogRun(std::size_t done, std::size_t total, const bench::RunResult& r) {
  const exploration::RunMetrics& m = r.metrics;
  spdlog::info(
      "bench: [{}/{}] {}: {} {:.2f} % coverage, {} sensing ops, {:.1f} m, decision "
      "median {:.1f} ms, {:.1f} s ({})",
      done, total, r.spec.id, m.outcome, 100.0 * m.coverage, m.sensing_operations, m.distance_m,
      m.decision_ms.median, r.seconds, m.reason);
}

// Fleet runs use the fresh-domain candidates (dds_setup.hpp: ports outside the ephemeral range),
// run i the i-th after a fresh first one, so that runs in parallel never share a domain.
std::uint32_t FleetDomain(const std::vector<std::uint32_t>& candidates, std::size_t first,
                          std::size_t run) {
  return candidates[(first + run) % candidates.size()];
}

// Runs the plan on `jobs` threads; a slot stays empty for a run that was not started.
std::vector<bench::RunResult> RunAll(const std::vector<bench::RunSpec>& runs, const Inputs& in,
                                     const BenchArgs& args) {
  std::vector<std::optional<bench::RunResult>> slots(runs.size());
  const bool fleet = std::any_of(runs.begin(), runs.end(), [](const bench::RunSpec& r) {
    return r.robots > 0;
  });
  const std::vector<std::uint32_t> domains =
      fleet ? FreshDomainCandidates() : std::vector<std::uint32_t>{};
  const std::size_t first_domain = fleet ? PickFreeDomain(domains) : 0;
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  const auto worker = [&] {
    for (;;) {
      if (g_stop_after_run.load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= runs.size()) return;
      const std::string dir = OutputPath(OutputPath(args.out_dir, "runs"), runs[i].id);
      PrepareOutputDir(dir);
      const world::World& world = in.worlds.at(runs[i].world_path);
      const config::SensorConfig& sensors = in.sensors.at(runs[i].sensor.Label());
      bench::RunResult result =
          runs[i].robots > 0
              ? RunFleet(runs[i], world, sensors, FleetDomain(domains, first_domain, i),
                         g_stop_now, dir)
              : bench::RunOne(runs[i], world, sensors, &g_stop_now, dir);
      const std::lock_guard<std::mutex> lock(mutex);
      LogRun(++done, runs.size(), result);
      slots[i] = std::move(result);
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < std::min(args.jobs, runs.size()); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  std::vector<bench::RunResult> out;
  for (std::optional<bench::RunResult>& s : slots)
    if (s) out.push_back(std::move(*s));
  return out;
}

std::vector<std::string> Notes(const BenchArgs& args, std::size_t planned, std::size_t done) {
  if (!args.report_from.empty())
    return {"merged from " + std::to_string(args.report_from.size()) + " runs.json file(s)"};
  return {std::to_string(done) + " of " + std::to_string(planned) + " planned runs finished",
          "decision times measured with --jobs " + std::to_string(args.jobs) +
              " (wall time, shared machine)"};
}

void WriteOutputs(const std::vector<bench::RunResult>& results, const BenchArgs& args,
                  std::size_t planned) {
  bench::SummaryContext context;
  context.notes = Notes(args, planned, results.size());
  context.decision_bin_width = args.bin_width;
  bench::WriteBenchOutputs(results, args.out_dir, context);
  bench::LogDecisionTimes(results, args.bin_width);
}

int Report(const BenchArgs& args) {
  const std::vector<bench::RunResult> results = bench::LoadRunsFiles(args.report_from);
  PrepareOutputDir(args.out_dir);
  WriteOutputs(results, args, results.size());
  std::size_t ok = 0;
  for (const bench::RunResult& r : results) ok += r.metrics.outcome == "OK" ? 1 : 0;
  spdlog::info("bench: report of {} runs ({} OK) in {}", results.size(), ok, args.out_dir);
  return ok == results.size() ? 0 : 1;
}

int RunBench(const BenchArgs& args) {
  if (args.jobs == 0) throw ConfigError("--jobs must be >= 1");
  if (args.bin_width == 0) throw ConfigError("--decision-bin must be >= 1");
  if (!args.report_from.empty()) return Report(args);
  const std::vector<bench::RunSpec> runs = bench::PlanRuns(args.request);
  const Inputs inputs = LoadInputs(runs);
  PrepareOutputDir(OutputPath(args.out_dir, "runs"));
  spdlog::info("bench: {} runs ({} worlds, {} sensor set-ups), {} jobs", runs.size(),
               inputs.worlds.size(), inputs.sensors.size(), args.jobs);
  g_stop_after_run.store(false);
  g_stop_now.store(false);
  const auto previous = std::signal(SIGINT, OnBenchSigint);
  const std::vector<bench::RunResult> results = RunAll(runs, inputs, args);
  std::signal(SIGINT, previous);
  WriteOutputs(results, args, runs.size());
  std::size_t ok = 0;
  for (const bench::RunResult& r : results) ok += r.metrics.outcome == "OK" ? 1 : 0;
  spdlog::info("bench: {} of {} runs OK ({} planned); wrote {}", ok, results.size(), runs.size(),
               OutputPath(args.out_dir, "summary.md"));
  return ok == runs.size() ? 0 : 1;
}

}  // namespace

void AddBenchVerb(CLI::App& app, VerbRunner& run) {
  auto args = std::make_shared<BenchArgs>();
  bench::BenchRequest& r = args->request;
  auto* cmd = app.add_subcommand(
      "bench", "Run strategies x worlds x seeds x sensors side by side (CSV, JSON, Markdown, SVG)");
  cmd->add_option("--worlds", r.worlds, "world files or directories of them (required)")
      ->delimiter(',');
  cmd->add_option("--strategies", r.strategies,
                  "comma list of paper (glimpse), paper-predicted, nearest-frontier, gain-distance")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--seeds", r.seeds, "comma list of seeds")->delimiter(',')->capture_default_str();
  cmd->add_option("--sensors", r.sensors, "comma list of sensor YAML files (default: built-in)")
      ->delimiter(',');
  cmd->add_option("--fov-deg", r.fovs_deg, "comma list of laser fields of view to override, deg")
      ->delimiter(',');
  cmd->add_option("--range-m", r.ranges_m, "comma list of laser maximum ranges to override, m")
      ->delimiter(',');
  cmd->add_flag(
      "--no-matching", [args](std::int64_t) { args->request.matching = false; },
      "scan matching off");
  cmd->add_flag(
      "--no-odometry-noise", [args](std::int64_t) { args->request.odometry_noise = false; },
      "perfect odometry");
  cmd->add_option("--odometry-noise-scale", r.odometry_noise_scale,
                  "multiplies the sensor files' odometry variances")
      ->capture_default_str();
  cmd->add_option("--edge-change", r.edge_change_m,
                  "a visit counts toward giving up a free edge only while its length stays "
                  "within this (metres; 0: every visit counts)")
      ->capture_default_str();
  cmd->add_option("--max-steps", r.max_steps, "EXPLORATION iterations per run before NOK")
      ->capture_default_str();
  cmd->add_option("--max-seconds", r.max_seconds,
                  "wall-clock budget per run, then NOK after the current step (0: none)")
      ->capture_default_str();
  cmd->add_option("--robots", r.robots,
                  "comma list of fleet sizes: each run becomes a `fleetmap sim` with K "
                  "robot_agent processes over DDS (strategies paper-predicted, "
                  "nearest-frontier, gain-distance; default strategy paper-predicted)")
      ->delimiter(',');
  cmd->add_option("--jobs", args->jobs, "runs in parallel")->capture_default_str();
  cmd->add_option("--decision-bin", args->bin_width, "regions per bin of the decision-time curve")
      ->capture_default_str();
  cmd->add_option("--report-from", args->report_from,
                  "runs.json files of earlier benchmarks: merge them and rewrite the reports "
                  "in --out without running")
      ->delimiter(',')
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->callback([&run, args, cmd] {
    // The in-process default strategies include the glimpse mode, which the fleet lacks.
    if (!args->request.robots.empty() && cmd->count("--strategies") == 0)
      args->request.strategies = {"paper-predicted"};
    run = [args] { return RunBench(*args); };
  });
}

}  // namespace fleetmap::cli
