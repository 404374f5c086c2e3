#pragma once
// One fleet run of `fleetmap bench --robots` (issue 4, section 6): what `fleetmap sim` does
// (verb_sim.cpp: the central_planner and K robot_agent processes over DDS, then the scoring)
// for one bench::RunSpec with RunSpec::robots = K, read back into a bench::RunResult with the
// fleet figures of its metrics.json and the planner's decision times.
#include <atomic>
#include <cstdint>
#include <string>

#include "shared/bench/bench_runner.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::cli {

// Runs `spec` on DDS domain `domain` into the existing folder `dir`; `stop` reading true stops
// the processes cleanly (the run is scored as interrupted). A run that could not be set up or
// left no result gives a result with `error` set (outcome "ERROR"), so one failing run does not
// end the benchmark.
bench::RunResult RunFleet(const bench::RunSpec& spec, const world::World& world,
                          const config::SensorConfig& sensors, std::uint32_t domain,
                          const std::atomic<bool>& stop, const std::string& dir);

}  // namespace fleetmap::cli
