#include "shared/bench/bench_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <system_error>

#include "shared/common/errors.hpp"

namespace fleetmap::bench {
namespace {

namespace fs = std::filesystem;

std::string Shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

bool IsWorldFile(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".world" || ext == ".sdf" || ext == ".yaml" || ext == ".json";
}

template <typename T>
void RequireUnique(const std::vector<T>& values, const std::string& flag) {
  std::set<T> seen;
  for (const T& v : values)
    if (!seen.insert(v).second) throw ConfigError(flag + ": value listed twice");
}

void CheckFleet(const BenchRequest& r) {
  if (r.robots.empty()) return;
  RequireUnique(r.robots, "--robots");
  for (const std::size_t k : r.robots)
    if (k == 0 || k > 64) throw ConfigError("--robots: " + std::to_string(k) + " is not in 1..64");
  for (const std::string& s : r.strategies)
    if (!FleetStrategy(s))
      throw ConfigError("--strategies: '" + s +
                        "' cannot run with --robots (the fleet runs "
                        "paper-predicted, nearest-frontier or gain-distance)");
  if (!r.fovs_deg.empty() || !r.ranges_m.empty())
    throw ConfigError("--fov-deg and --range-m cannot be used with --robots: give sensor files");
  if (r.edge_change_m != 0.0) throw ConfigError("--edge-change cannot be used with --robots");
}

void Check(const BenchRequest& r) {
  if (r.worlds.empty()) throw ConfigError("--worlds: at least one world file or directory");
  if (r.strategies.empty()) throw ConfigError("--strategies: at least one strategy");
  if (r.seeds.empty()) throw ConfigError("--seeds: at least one seed");
  if (r.max_steps == 0) throw ConfigError("--max-steps must be >= 1");
  if (!(r.edge_change_m >= 0.0 && std::isfinite(r.edge_change_m)))
    throw ConfigError("--edge-change must be >= 0 (metres; 0: off)");
  if (!(r.max_seconds >= 0.0 && std::isfinite(r.max_seconds)))
    throw ConfigError("--max-seconds must be >= 0, got " + Shortest(r.max_seconds));
  if (!(r.odometry_noise_scale >= 0.0 && std::isfinite(r.odometry_noise_scale)))
    throw ConfigError("--odometry-noise-scale must be >= 0, got " +
                      Shortest(r.odometry_noise_scale));
  for (const double f : r.fovs_deg)
    if (!(f > 0.0 && f <= 360.0))
      throw ConfigError("--fov-deg: " + Shortest(f) + " is not in (0, 360]");
  for (const double m : r.ranges_m)
    if (!(m > 0.0 && std::isfinite(m)))
      throw ConfigError("--range-m: " + Shortest(m) + " must be > 0");
  for (const std::string& s : r.sensors)
    if (!fs::is_regular_file(s)) throw ConfigError("--sensors: no such file '" + s + "'");
  for (const std::string& s : r.strategies) StrategyFromName(s);
  RequireUnique(r.strategies, "--strategies");
  RequireUnique(r.seeds, "--seeds");
  RequireUnique(r.fovs_deg, "--fov-deg");
  RequireUnique(r.ranges_m, "--range-m");
  CheckFleet(r);
}

}  // namespace

std::string SensorVariant::Label() const {
  std::string label = path.empty() ? "default" : fs::path(path).stem().string();
  if (fov_deg > 0.0) label += "_fov" + Shortest(fov_deg);
  if (range_m > 0.0) label += "_r" + Shortest(range_m);
  return label;
}

bool FleetStrategy(const std::string& name) {
  return name == "paper-predicted" || name == "nearest-frontier" || name == "gain-distance";
}

std::string RunSpec::Label() const {
  return robots == 0
             ? strategy
             : strategy + ", " + std::to_string(robots) + (robots == 1 ? " robot" : " robots");
}

planner::Strategy StrategyFromName(const std::string& name) {
  if (name == "paper" || name == "paper-glimpse") return planner::Strategy::kPaperGlimpse;
  if (name == "paper-predicted") return planner::Strategy::kPaperPredicted;
  if (name == "nearest-frontier") return planner::Strategy::kNearestFrontier;
  if (name == "gain-distance") return planner::Strategy::kGainMinusDistance;
  throw ConfigError("--strategies: '" + name +
                    "': expected paper, paper-predicted, nearest-frontier or gain-distance");
}

std::vector<std::string> ExpandWorldPaths(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const fs::directory_entry& e : fs::directory_iterator(p, ec))
        if (e.is_regular_file() && IsWorldFile(e.path())) found.push_back(e.path().string());
      if (found.empty()) throw ConfigError("--worlds: directory '" + p + "' holds no world file");
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      throw ConfigError("--worlds: no such file or directory '" + p + "'");
    }
  }
  std::set<std::string> stems;
  for (const std::string& p : out)
    if (!stems.insert(fs::path(p).stem().string()).second)
      throw ConfigError("--worlds: two worlds named '" + fs::path(p).stem().string() + "'");
  return out;
}

std::vector<SensorVariant> SensorVariants(const BenchRequest& request) {
  const std::vector<std::string> files =
      request.sensors.empty() ? std::vector<std::string>{""} : request.sensors;
  const std::vector<double> fovs =
      request.fovs_deg.empty() ? std::vector<double>{0.0} : request.fovs_deg;
  const std::vector<double> ranges =
      request.ranges_m.empty() ? std::vector<double>{0.0} : request.ranges_m;
  std::vector<SensorVariant> out;
  for (const std::string& f : files)
    for (const double fov : fovs)
      for (const double range : ranges) out.push_back({f, fov, range});
  return out;
}

namespace {

RunSpec MakeRun(const BenchRequest& request, const std::string& world, const SensorVariant& sensor,
                const std::string& strategy, std::uint64_t seed, std::size_t robots,
                bool several_sensors) {
  RunSpec r{world,
            fs::path(world).stem().string(),
            strategy,
            StrategyFromName(strategy),
            seed,
            sensor,
            request.matching,
            request.odometry_noise,
            request.odometry_noise_scale,
            request.max_steps,
            request.max_seconds,
            request.edge_change_m,
            "",
            robots};
  r.id = r.world_name + "_" + strategy + "_" + std::to_string(seed);
  if (several_sensors) r.id += "_" + sensor.Label();
  if (robots > 0) r.id += "_k" + std::to_string(robots);
  return r;
}

// The fleet sizes of the plan; {0} (one robot in-process) without --robots.
std::vector<std::size_t> FleetSizes(const BenchRequest& request) {
  return request.robots.empty() ? std::vector<std::size_t>{0} : request.robots;
}

}  // namespace

std::vector<RunSpec> PlanRuns(const BenchRequest& request) {
  Check(request);
  const std::vector<SensorVariant> sensors = SensorVariants(request);
  std::set<std::string> labels;
  for (const SensorVariant& s : sensors)
    if (!labels.insert(s.Label()).second)
      throw ConfigError("--sensors: two sensor set-ups named '" + s.Label() + "'");
  std::vector<RunSpec> runs;
  for (const std::string& world : ExpandWorldPaths(request.worlds))
    for (const SensorVariant& sensor : sensors)
      for (const std::string& strategy : request.strategies)
        for (const std::uint64_t seed : request.seeds)
          for (const std::size_t k : FleetSizes(request))
            runs.push_back(MakeRun(request, world, sensor, strategy, seed, k, sensors.size() > 1));
  return runs;
}

}  // namespace fleetmap::bench
