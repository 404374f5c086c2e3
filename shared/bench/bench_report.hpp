#pragma once
// The machine-readable outputs of `fleetmap bench` (issue 3, section 5): DIR/runs.csv (one row
// per run, the metrics of ARCHITECTURE.md "Metrics" as columns), DIR/runs.json (the runs with
// their full metrics.json documents and the decision samples) and DIR/decision_ms_vs_regions.csv
// (the binned decision-time curve). Building the texts only; the caller writes them.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shared/bench/bench_runner.hpp"
#include "shared/bench/bench_stats.hpp"

namespace fleetmap::bench {

// The header of runs.csv, in column order.
const std::vector<std::string>& RunsCsvColumns();

// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string CsvField(const std::string& text);

// runs.csv: the header and one row per result, in the results' order.
std::string RunsCsv(const std::vector<RunResult>& results);

// The free edges left at the end by verdict, "unreachable:2 given_up_after_visits:1" ("" when
// none).
std::string FreeEdgeVerdicts(const exploration::RunMetrics& metrics);

// runs.json: {"runs": [{id, world, world_path, strategy, seed, sensor (label), sensor_path,
// sensor_fov_override_deg, sensor_range_override_m, fov_deg, range_m (the laser used),
// matching, odometry_noise, odometry_noise_scale, max_steps, max_seconds, seconds, timed_out,
// error, robots (0: in-process), fleet (FleetJson), metrics (the run's metrics.json),
// decisions: [[regions, ms], ...]}, ...]}; bench_load.hpp reads it back.
nlohmann::json RunsJson(const std::vector<RunResult>& results);

// A fleet run's FleetFigures under their field names (zeros for an in-process run).
nlohmann::json FleetJson(const FleetFigures& figures);

// decision_ms_vs_regions.csv: regions_lo, regions_hi (exclusive), decisions, mean_regions,
// median_ms, p90_ms, max_ms.
std::string DecisionCsv(const std::vector<DecisionBin>& bins);

}  // namespace fleetmap::bench
