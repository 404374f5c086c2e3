#include "shared/bench/bench_tables.hpp"

#include <algorithm>
#include <map>

#include "shared/bench/bench_report.hpp"
#include "shared/bench/bench_stats.hpp"
#include "shared/bench/markdown_table.hpp"

namespace fleetmap::bench {
namespace {

std::string N(std::size_t n) {
  return std::to_string(n);
}

// The strategies in the order they first appear.
std::vector<std::string> Strategies(const std::vector<RunResult>& results) {
  std::vector<std::string> out;
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) { return r.spec.Label(); }))
    out.push_back(g.key);
  return out;
}

// How often the first strategy needed fewer, as many or more operations than another, and
// the totals over the cases counted; negative values (never reached) are not counted.
struct Tally {
  std::size_t fewer = 0, same = 0, more = 0;
  double first_total = 0.0, other_total = 0.0;
  void Add(double first, double other) {
    if (first < 0.0 || other < 0.0) return;
    fewer += first < other ? 1 : 0;
    same += first == other ? 1 : 0;
    more += first > other ? 1 : 0;
    first_total += first;
    other_total += other;
  }
  std::string Text() const {
    return "fewer in " + N(fewer) + ", as many in " + N(same) + ", more in " + N(more) +
           " cases (totals " + Fixed(first_total, 0) + " vs " + Fixed(other_total, 0) + ")";
  }
};

}  // namespace

std::string SensingComparison(const std::vector<RunResult>& results) {
  const std::vector<std::string> strategies = Strategies(results);
  if (strategies.size() < 2) return "";
  MarkdownRows rows;
  std::vector<Tally> total(strategies.size()), to99(strategies.size());
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) {
         return r.spec.world_name + "\n" + r.spec.sensor.Label() + "\n" +
                std::to_string(r.spec.seed);
       })) {
    std::map<std::string, const exploration::RunMetrics*> by_strategy;
    for (const RunResult* r : g.runs) by_strategy[r->spec.Label()] = &r->metrics;
    const RunSpec& spec = g.runs.front()->spec;
    std::vector<std::string> row = {spec.world_name, spec.sensor.Label(), N(spec.seed)};
    const auto first = by_strategy.find(strategies[0]);
    for (std::size_t i = 0; i < strategies.size(); ++i) {
      const auto it = by_strategy.find(strategies[i]);
      if (it == by_strategy.end()) {
        row.push_back("-");
        continue;
      }
      row.push_back(N(it->second->sensing_operations) + " (" +
                    FixedOrDash(SensingTo(*it->second, 0.99), 0) + ")");
      if (i == 0 || first == by_strategy.end()) continue;
      total[i].Add(static_cast<double>(first->second->sensing_operations),
                   static_cast<double>(it->second->sensing_operations));
      to99[i].Add(SensingTo(*first->second, 0.99), SensingTo(*it->second, 0.99));
    }
    rows.push_back(row);
  }
  std::string out =
      "## Sensing operations per world\n\nAll sensing operations of the run "
      "(in brackets: when the coverage first reached 99 %, - never).\n\n" +
      MarkdownTable(Concat({"world", "sensor", "seed"}, strategies), rows);
  for (std::size_t i = 1; i < strategies.size(); ++i) {
    out += "- " + strategies[0] + " vs " + strategies[i] + ", all operations: " + total[i].Text() +
           ".\n";
    out += "- " + strategies[0] + " vs " + strategies[i] +
           ", operations to 99 % (cases where "
           "both reached it): " +
           to99[i].Text() + ".\n";
  }
  return out + "\n";
}

std::string SensorStudyTable(const std::vector<RunResult>& results) {
  if (GroupRuns(results, [](const RunResult& r) { return r.spec.sensor.Label(); }).size() < 2)
    return "";
  MarkdownRows rows;
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) {
         return r.spec.Label() + "\n" + r.spec.sensor.Label();
       })) {
    const GroupStats s = Summarise(g.runs);
    const RunResult& r = *g.runs.front();
    rows.push_back({r.spec.Label(), r.spec.sensor.Label(), Fixed(r.fov_deg, 0), Fixed(r.range_m, 1),
                    N(s.runs), N(s.ok), Fixed(s.sensing_mean, 1), Fixed(s.distance_mean, 1),
                    Fixed(s.rotation_mean, 1), Fixed(100.0 * s.coverage_mean, 2),
                    Fixed(s.decision_median, 1)});
  }
  return "## Sensor study (paper section 5, question 3)\n\nMeans per run over the worlds and "
         "seeds.\n\n" +
         MarkdownTable({"strategy", "sensor", "fov deg", "range m", "runs", "OK", "sensing ops",
                        "distance m", "rotation rad", "coverage %", "decision ms median"},
                       rows);
}

std::string DecisionTable(const std::vector<RunResult>& results, std::size_t width) {
  MarkdownRows rows;
  for (const DecisionBin& b : BinDecisions(results, width))
    rows.push_back({N(b.lo) + "-" + N(b.hi - 1), N(b.count), Fixed(b.median, 1), Fixed(b.p90, 1),
                    Fixed(b.max, 1)});
  return "## Decision time against integrated regions\n\nSELECT_NEW_POS wall time per step "
         "(glimpse travel excluded), pooled over the runs; largest region count reached: " +
         N(MaxRegions(results)) + ".\n\n" +
         MarkdownTable({"regions", "decisions", "median ms", "p90 ms", "max ms"}, rows);
}

std::string FailureTable(const std::vector<RunResult>& results) {
  MarkdownRows rows;
  for (const RunResult& r : results) {
    const exploration::RunMetrics& m = r.metrics;
    const bool good = m.outcome == "OK" && m.coverage >= 0.99 && m.safe_region_violations == 0 &&
                      m.wall_crossings == 0;
    if (good) continue;
    rows.push_back({r.spec.id, m.outcome, Fixed(100.0 * m.coverage, 2),
                    N(m.safe_region_violations) + " / " + N(m.wall_crossings), m.reason,
                    FreeEdgeVerdicts(m)});
  }
  if (rows.empty()) return "## Runs short of OK with >= 99 %\n\nNone.\n\n";
  return "## Runs short of OK with >= 99 %\n\n" +
         MarkdownTable({"run", "outcome", "coverage %", "C_r- violations / wall crossings",
                        "reason", "free edges left"},
                       rows);
}

namespace {

// Smallest over largest per-robot explored area (1 for one robot, 0 when none explored).
double AreaShare(const exploration::RunMetrics& m) {
  double lo = 0.0, hi = 0.0;
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    const double a = m.robots[i].explored_area_m2;
    lo = i == 0 ? a : std::min(lo, a);
    hi = std::max(hi, a);
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

double LongestRobotDistance(const exploration::RunMetrics& m) {
  double out = 0.0;
  for (const exploration::RobotMetrics& r : m.robots) out = std::max(out, r.distance_m);
  return out;
}

}  // namespace

std::string FleetTable(const std::vector<RunResult>& results) {
  MarkdownRows rows;
  for (const RunResult& r : results) {
    if (r.spec.robots == 0) continue;
    const exploration::RunMetrics& m = r.metrics;
    const FleetFigures& f = r.fleet;
    rows.push_back({r.spec.world_name,
                    r.spec.sensor.Label(),
                    r.spec.strategy,
                    N(r.spec.robots),
                    m.outcome,
                    Fixed(100.0 * m.coverage, 2),
                    Fixed(m.distance_m, 1),
                    Fixed(LongestRobotDistance(m), 1),
                    N(m.sensing_operations),
                    FixedOrDash(m.distance_to_90_m),
                    FixedOrDash(m.distance_to_99_m),
                    Fixed(m.overlap, 2),
                    Fixed(AreaShare(m), 2),
                    Fixed(100.0 * m.wall_error_m, 1),
                    Fixed(m.decision_ms.median, 1),
                    Fixed(f.planner_cpu_ms_per_decision, 1),
                    Fixed(f.latency_ms_median, 1),
                    Fixed(f.latency_ms_p99, 1),
                    Fixed(f.planner_rss_mib, 0),
                    Fixed(f.agent_rss_mib_max, 0),
                    Fixed(r.seconds, 0)});
  }
  if (rows.empty()) return "";
  return "## Fleet runs over DDS\n\nOne row per `fleetmap sim` run (a central_planner and K "
         "robot_agent processes on this host). Distances to 90 / 99 % coverage are summed over "
         "the fleet; overlap is the sum of the per-robot areas over the union, minus 1; area "
         "share is the smallest over the largest per-robot explored area; latency runs from a "
         "region's reception to the next assignment; RSS is the peak resident memory.\n\n" +
         MarkdownTable({"world",
                        "sensor",
                        "strategy",
                        "K",
                        "outcome",
                        "coverage %",
                        "distance m",
                        "longest robot m",
                        "sensing ops",
                        "d90 m",
                        "d99 m",
                        "overlap",
                        "area share",
                        "wall error cm",
                        "decision ms median",
                        "planner CPU ms / decision",
                        "latency ms median",
                        "latency ms p99",
                        "planner RSS MiB",
                        "largest agent RSS MiB",
                        "wall s"},
                       rows);
}

}  // namespace fleetmap::bench
