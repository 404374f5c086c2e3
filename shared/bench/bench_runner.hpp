#pragma once
// One run of `fleetmap bench`: the in-process EXPLORATION(R, W) loop of shared/exploration on
// a loaded world and sensor set-up, its metrics (ARCHITECTURE.md "Metrics") and its decision
// times against the number of integrated regions (issue 3: "median at most 20 ms per decision
// with 500 integrated regions, and how it grows with the number of regions"). Writes the run's
// metrics.json and map.svg into its folder.
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "shared/bench/bench_plan.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/exploration/exploration_options.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::bench {

// One SELECT_NEW_POS call sequence of a step: the regions integrated in the map when it ran
// and its wall time (StepRecord::decision_ms, glimpse travel excluded).
struct DecisionSample {
  std::size_t regions = 0;
  double ms = 0.0;
};

// What a fleet run (`fleetmap sim`, RunSpec::robots > 0) measured beyond the exploration
// metrics (issue 4, section 6), from its metrics.json.
struct FleetFigures {
  double latency_ms_median = 0.0;  // a region's reception to the next assignment
  double latency_ms_p99 = 0.0;
  double planner_cpu_ms_per_decision = 0.0;  // user + system CPU of the planner process
  double planner_rss_mib = 0.0;              // peak resident memory
  double agent_rss_mib_max = 0.0;            // of the largest agent process
};

// Everything the reports need about one finished run.
struct RunResult {
  RunSpec spec;
  exploration::RunMetrics metrics;
  std::vector<DecisionSample> decisions;
  double fov_deg = 0.0;  // the laser actually used
  double range_m = 0.0;
  double seconds = 0.0;    // wall time of the whole run
  bool timed_out = false;  // stopped by the spec's max_seconds (outcome NOK)
  FleetFigures fleet;      // fleet runs only
  // Set when the run could not be set up (e.g. no free start pose); outcome is then "ERROR".
  std::string error;
};

// The sensor file (or the defaults) with the variant's overrides: the field of view keeps one
// beam per degree (fov + 1 beams, 360 for a full circle) and the range override also becomes
// the region builder's range (local_region.range_limit_m = 0). Throws like LoadSensorConfig,
// and ConfigError when the range is not above the laser's range_min.
config::SensorConfig LoadSensorVariant(const SensorVariant& variant);

// The decision of step i ran with the regions of the steps before it (their scans and
// glimpses, added at the start of step i) plus step i's own scan; steps that made no
// decision (the final OK step) are left out.
std::vector<DecisionSample> DecisionSamples(const std::vector<exploration::StepRecord>& steps);

// The exploration options of a run (strategy, seed, max steps, matching, odometry noise).
exploration::ExplorationOptions OptionsFor(const RunSpec& spec);

// Runs `spec` to OK or NOK on copies of `world` and `sensors`, step by step (a debug log line
// per step). When `stop_now` (may be null) reads true, or the run is over the spec's
// max_seconds, the loop stops after its current step (NOK "interrupted", or the budget as
// the reason). When `run_dir` is not empty the
// run's metrics.json and map.svg are written there (the folder must exist). An exception from
// the run (e.g. std::invalid_argument: no free start pose) gives a result with `error`, so
// that one failing run does not end the benchmark.
RunResult RunOne(const RunSpec& spec, const world::World& world,
                 const config::SensorConfig& sensors, const std::atomic<bool>* stop_now,
                 const std::string& run_dir);

}  // namespace fleetmap::bench
