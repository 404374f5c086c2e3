#pragma once
// The comparison sections of the benchmark's summary.md (bench_summary.hpp), each a Markdown
// heading with its table, or "" when it does not apply to the results.
#include <cstddef>
#include <string>
#include <vector>

#include "shared/bench/bench_runner.hpp"

namespace fleetmap::bench {

// Sensing operations of every strategy side by side per (world, sensor, seed), all of them and
// up to 99 % coverage, and for each strategy after the first the number of cases where the
// first used fewer, as many or more, with the totals (issue 3: "the paper's strategy needs
// fewer sensing operations than nearest frontier"). "" with a single strategy.
std::string SensingComparison(const std::vector<RunResult>& results);

// The paper's question 3 (section 5): per strategy and sensor set-up (field of view, range)
// the mean sensing operations, distance, coverage and OK count. "" with a single set-up.
std::string SensorStudyTable(const std::vector<RunResult>& results);

// Decision time (median, p90, max) per bin of `width` integrated regions, and the largest
// number of regions reached.
std::string DecisionTable(const std::vector<RunResult>& results, std::size_t width);

// The fleet runs (RunSpec::robots > 0), one row each: the multi-robot benchmark of issue 4,
// section 6 (distances, overlap, how evenly the map is shared, latency, planner CPU per
// decision, memory per process). "" without fleet runs.
std::string FleetTable(const std::vector<RunResult>& results);

// Every run that did not end OK with >= 99 % coverage, or drove outside C_r- or through a
// wall: outcome, coverage, reason and the free edges left by verdict.
std::string FailureTable(const std::vector<RunResult>& results);

}  // namespace fleetmap::bench
