#include "shared/bench/bench_plots.hpp"

#include <map>
#include <set>

#include "shared/bench/bench_chart.hpp"
#include "shared/bench/markdown_table.hpp"

namespace fleetmap::bench {
namespace {

// "strategy" or "strategy / sensor" when the results hold several sensor set-ups.
std::string CurveKey(const RunResult& r, bool with_sensor) {
  return with_sensor ? r.spec.Label() + " / " + r.spec.sensor.Label() : r.spec.Label();
}

std::vector<LegendEntry> Legend(const std::vector<RunGroup>& groups) {
  std::vector<LegendEntry> out;
  for (std::size_t i = 0; i < groups.size(); ++i)
    out.push_back({groups[i].key, PaletteColour(i), ""});
  return out;
}

}  // namespace

bool HasSensorStudy(const std::vector<RunResult>& results) {
  return GroupRuns(results, [](const RunResult& r) { return r.spec.sensor.Label(); }).size() > 1;
}

viz::SvgDocument CoveragePlot(const std::vector<RunResult>& results, CoverageAxis axis) {
  const bool with_sensor = HasSensorStudy(results);
  const std::vector<RunGroup> groups =
      GroupRuns(results, [&](const RunResult& r) { return CurveKey(r, with_sensor); });
  std::vector<ChartSeries> series;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    for (const RunResult* r : groups[i].runs) {
      ChartSeries s;
      s.colour = PaletteColour(i);
      s.width_px = 1.2;
      s.opacity = 0.75;
      for (const exploration::CoveragePoint& p : r->metrics.coverage_curve)
        s.points.push_back({axis == CoverageAxis::kDistance
                                ? p.distance_m
                                : static_cast<double>(p.sensing_operations),
                            100.0 * p.coverage});
      series.push_back(std::move(s));
    }
  }
  ChartOptions o;
  const bool by_distance = axis == CoverageAxis::kDistance;
  o.title = by_distance ? "Coverage over distance travelled (one curve per run)"
                        : "Coverage over sensing operations (one curve per run)";
  o.x_label = by_distance ? "distance travelled (m)" : "sensing operations";
  o.y_label = "coverage of the reachable free space (%)";
  o.y_min = 0.0;
  o.y_max = 100.0;
  return LineChart(series, Legend(groups), o);
}

viz::SvgDocument DecisionPlot(const std::vector<RunResult>& results,
                              const std::vector<DecisionBin>& bins, double target_ms) {
  ChartSeries all;
  all.colour = "#9e9e9e";
  all.line = false;
  all.markers = true;
  all.marker_px = 1.5;
  all.opacity = 0.5;
  for (const RunResult& r : results)
    for (const DecisionSample& d : r.decisions)
      all.points.push_back({static_cast<double>(d.regions), d.ms});
  ChartSeries median{.colour = PaletteColour(0), .width_px = 2.0, .markers = true};
  ChartSeries p90{.colour = PaletteColour(1), .width_px = 1.5, .dash = "4,3", .markers = true};
  for (const DecisionBin& b : bins) {
    median.points.push_back({b.mean_regions, b.median});
    p90.points.push_back({b.mean_regions, b.p90});
  }
  ChartOptions o;
  o.title = "Decision time (SELECT_NEW_POS) over integrated regions";
  o.x_label = "integrated regions (sensing operations so far)";
  o.y_label = "decision time (ms)";
  o.reference = true;
  o.reference_y = target_ms;
  o.reference_label = "target " + Fixed(target_ms, 0) + " ms";
  return LineChart({all, median, p90},
                   {{"each decision", all.colour, ""},
                    {"bin median", median.colour, ""},
                    {"bin p90", p90.colour, "4,3"}},
                   o);
}

viz::SvgDocument SensorStudyPlot(const std::vector<RunResult>& results, StudyMetric metric) {
  std::set<double> fovs;
  for (const RunResult& r : results) fovs.insert(r.fov_deg);
  const bool by_fov = fovs.size() > 1;
  // curve key -> x -> values
  std::map<std::string, std::map<double, std::vector<double>>> curves;
  std::vector<std::string> order;
  for (const RunResult& r : results) {
    const std::string key =
        by_fov ? r.spec.Label() + ", range " + Fixed(r.range_m, 1) + " m" : r.spec.Label();
    if (!curves.contains(key)) order.push_back(key);
    const double y = metric == StudyMetric::kDistance
                         ? r.metrics.distance_m
                         : static_cast<double>(r.metrics.sensing_operations);
    curves[key][by_fov ? r.fov_deg : r.range_m].push_back(y);
  }
  std::vector<ChartSeries> series;
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < order.size(); ++i) {
    ChartSeries s{.colour = PaletteColour(i), .width_px = 2.0, .markers = true};
    for (const auto& [x, ys] : curves[order[i]]) {
      double sum = 0.0;
      for (const double y : ys) sum += y;
      s.points.push_back({x, sum / static_cast<double>(ys.size())});
    }
    series.push_back(std::move(s));
    legend.push_back({order[i], PaletteColour(i), ""});
  }
  ChartOptions o;
  const bool ops = metric == StudyMetric::kSensingOperations;
  o.title = std::string(ops ? "Sensing operations" : "Distance travelled") + " against the " +
            (by_fov ? "field of view" : "maximum range") + " (mean over worlds and seeds)";
  o.x_label = by_fov ? "field of view (deg)" : "maximum range (m)";
  o.y_label = ops ? "sensing operations" : "distance travelled (m)";
  return LineChart(series, legend, o);
}

}  // namespace fleetmap::bench
