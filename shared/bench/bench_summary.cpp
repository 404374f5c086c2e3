#include "shared/bench/bench_summary.hpp"

#include "shared/bench/bench_tables.hpp"
#include "shared/bench/markdown_table.hpp"

namespace fleetmap::bench {
namespace {

std::string N(std::size_t n) {
  return std::to_string(n);
}

const std::vector<std::string> kStatHeader = {"runs",
                                              "OK",
                                              "OK and >= 99 %",
                                              "coverage % mean (min)",
                                              "sensing ops",
                                              "ops to 90 %",
                                              "ops to 99 %",
                                              "distance m",
                                              "to 90 % m",
                                              "to 99 % m",
                                              "rotation rad",
                                              "map IoU",
                                              "wall error cm",
                                              "loc. error cm",
                                              "decision ms median / p99",
                                              "C_r- violations",
                                              "wall crossings"};

// `lead` cells followed by the group's statistics (kStatHeader).
std::vector<std::string> StatRow(const std::vector<std::string>& lead, const GroupStats& g) {
  return Concat(
      lead, {N(g.runs), N(g.ok), N(g.ok_and_99),
             Fixed(100.0 * g.coverage_mean, 2) + " (" + Fixed(100.0 * g.coverage_min, 2) + ")",
             Fixed(g.sensing_mean, 1), FixedOrDash(g.sensing_to_90_mean),
             FixedOrDash(g.sensing_to_99_mean), Fixed(g.distance_mean, 1),
             FixedOrDash(g.distance_to_90_mean), FixedOrDash(g.distance_to_99_mean),
             Fixed(g.rotation_mean, 1), Fixed(g.iou_mean, 3), Fixed(100.0 * g.wall_error_mean, 1),
             Fixed(100.0 * g.localization_error_mean, 1),
             Fixed(g.decision_median, 1) + " / " + Fixed(g.decision_p99, 1),
             N(g.safe_region_violations), N(g.wall_crossings)});
}

std::string StrategyTable(const std::vector<RunResult>& results) {
  MarkdownRows rows;
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) {
         return r.spec.Label() + "\n" + r.spec.sensor.Label();
       })) {
    const GroupStats s = Summarise(g.runs);
    const RunSpec& spec = g.runs.front()->spec;
    rows.push_back(Concat(StatRow({spec.Label(), spec.sensor.Label()}, s),
                          {N(s.sensing_total), Fixed(s.seconds, 0)}));
  }
  return "## Per strategy, all worlds\n\nMeans per run (coverage also its minimum); distances "
         "to 90/99 % over the runs that reached them; decision times pooled over all "
         "decisions; violations and crossings summed.\n\n" +
         MarkdownTable(Concat(Concat({"strategy", "sensor"}, kStatHeader),
                              {"sensing ops total", "run time s"}),
                       rows);
}

std::string WorldTable(const std::vector<RunResult>& results) {
  MarkdownRows rows;
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) {
         return r.spec.world_name + "\n" + r.spec.Label() + "\n" + r.spec.sensor.Label();
       })) {
    const RunSpec& spec = g.runs.front()->spec;
    rows.push_back(
        StatRow({spec.world_name, spec.Label(), spec.sensor.Label()}, Summarise(g.runs)));
  }
  return "## Per world and strategy\n\n" +
         MarkdownTable(Concat({"world", "strategy", "sensor"}, kStatHeader), rows);
}

// The run settings present in the results, one line each with its number of runs.
std::vector<std::string> SettingsLines(const std::vector<RunResult>& results) {
  std::vector<std::string> lines;
  for (const RunGroup& g : GroupRuns(results, [](const RunResult& r) {
         const RunSpec& s = r.spec;
         return std::string("scan matching ") + (s.matching ? "on" : "off") + ", odometry noise " +
                (s.odometry_noise ? "on (scale " + Fixed(s.odometry_noise_scale, 2) + ")"
                                  : std::string("off")) +
                ", max steps " + N(s.max_steps) +
                (s.max_seconds > 0.0 ? ", time budget " + Fixed(s.max_seconds, 0) + " s"
                                     : std::string());
       }))
    lines.push_back(g.key + ": " + N(g.runs.size()) + " runs");
  return lines;
}

}  // namespace

std::string SummaryMarkdown(const std::vector<RunResult>& results, const SummaryContext& context) {
  std::string out = "# " + context.title + "\n\n";
  for (const std::string& n : Concat(context.notes, SettingsLines(results))) out += "- " + n + "\n";
  out += "\n";
  out += StrategyTable(results);
  out += FleetTable(results);
  out += SensorStudyTable(results);
  out += SensingComparison(results);
  out += WorldTable(results);
  out += DecisionTable(results, context.decision_bin_width);
  out += FailureTable(results);
  return out;
}

}  // namespace fleetmap::bench
