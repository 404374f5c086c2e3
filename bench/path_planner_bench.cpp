// Side-by-side benchmark of the admissible-path planners (issue 3, section 2) on KTH floor
// plans (Aydemir et al., IROS 2012): safe region C_r- of the reachable free space, then for N
// seeded start/goal pairs the visibility graph, OMPL RRTConnect and OMPL PRM* (both with the
// exact motion validator). Prints a Markdown table, then one row per world for PathLengths from
// one start to 240 goals (the SELECT_NEW_POS workload); no asserts.
//
// usage: path_planner_bench [PAIRS=50] [OMPL_TIME_LIMIT_S=0.05] [WORLD...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "central_planner/core/path_planner.hpp"
#include "central_planner/core/segment_inside.hpp"
#include "central_planner/core/visibility_graph.hpp"
#include "shared/common/rng.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace {

using fleetmap::geometry::Vec2;
namespace fp = fleetmap::planner;
using Clock = std::chrono::steady_clock;

constexpr double kRadius = 0.25;

double Ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

std::size_t VertexCount(const fleetmap::geometry::MultiPolygon& region) {
  std::size_t n = 0;
  for (const auto& p : region) {
    n += p.outer.size();
    for (const auto& h : p.holes) n += h.size();
  }
  return n;
}

std::vector<Vec2> Points(const fp::RegionIndex& index, std::size_t count, std::uint64_t seed) {
  const auto box = index.Bounds();
  fleetmap::Rng rng = fleetmap::MakeRng(seed);
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
  std::vector<Vec2> points;
  while (points.size() < count) {
    const Vec2 p(ux(rng), uy(rng));
    if (index.Contains(p)) points.push_back(p);
  }
  return points;
}

struct Row {
  std::string planner;
  double build_ms = 0.0;
  std::vector<double> query_ms, ratio;
  int found = 0, admissible = 0, shorter_than_graph = 0;
};

void Print(const std::string& world, std::size_t vertices, const fp::VisibilityGraphPlanner& g,
           const std::vector<Row>& rows, std::size_t pairs) {
  for (const Row& r : rows) {
    std::printf("| %s | %zu | %zu/%zu | %s | %.1f | %.3f | %.3f | %d/%zu | %d | %d | %.3f | %.3f |\n",
                world.c_str(), vertices, g.NodeCount(), g.EdgeCount(), r.planner.c_str(), r.build_ms,
                Quantile(r.query_ms, 0.5), Quantile(r.query_ms, 0.9), r.found, pairs, r.admissible,
                r.shorter_than_graph, Quantile(r.ratio, 0.5), Quantile(r.ratio, 0.9));
  }
}

// One start to kGoals goals, as SELECT_NEW_POS calls it (about 240 candidates per decision),
// for kStarts seeded starts; also the largest difference to ShortestPath on the first start.
void BenchPathLengths(const std::string& name, const fp::VisibilityGraphPlanner& graph,
                      const fp::RegionIndex& index) {
  constexpr std::size_t kGoals = 240, kStarts = 20;
  const std::vector<Vec2> starts = Points(index, kStarts, 7);
  std::vector<double> ms;
  double max_diff = 0.0;
  int reachable = 0;
  for (std::size_t s = 0; s < kStarts; ++s) {
    const std::vector<Vec2> goals = Points(index, kGoals, 100 + s);
    const auto t0 = Clock::now();
    const std::vector<double> lengths = graph.PathLengths(starts[s], goals);
    ms.push_back(Ms(t0));
    for (std::size_t g = 0; g < goals.size(); ++g) {
      reachable += std::isfinite(lengths[g]);
      if (s != 0) continue;
      const fp::PathResult r = graph.ShortestPath(starts[s], goals[g]);
      const double want = r.ok() ? r.length_m : std::numeric_limits<double>::infinity();
      const double diff = std::isinf(want) && std::isinf(lengths[g]) ? 0.0 : std::abs(want - lengths[g]);
      max_diff = std::max(max_diff, diff);
    }
  }
  std::printf("| %s | PathLengths to %zu goals x %zu starts | median %.3f ms | p90 %.3f ms | "
              "reachable %d/%zu | max diff to ShortestPath %.2e m |\n",
              name.c_str(), kGoals, kStarts, Quantile(ms, 0.5), Quantile(ms, 0.9), reachable,
              kGoals * kStarts, max_diff);
}

void BenchWorld(const std::string& path, std::size_t pairs, double time_limit) {
  const auto world = fleetmap::world::LoadWorld(path);
  const auto starts = fleetmap::world::PickStartPoses(world, 1, kRadius, 1);
  if (starts.empty()) return void(std::printf("| %s | no start pose |\n", path.c_str()));
  const auto region =
      fp::ComputeSafeRegion(fleetmap::world::ReachableFreeSpace(world, starts, kRadius), {});
  const fp::RegionIndex index(region);
  const std::vector<Vec2> points = Points(index, 2 * pairs, 42);
  auto t0 = Clock::now();
  const fp::VisibilityGraphPlanner graph(region);
  std::vector<Row> rows(3);
  rows[0] = {"visibility_graph", Ms(t0), {}, {}, 0, 0, 0};
  std::vector<double> graph_len(pairs, 0.0);
  for (std::size_t k = 0; k < pairs; ++k) {
    t0 = Clock::now();
    const fp::PathResult r = graph.ShortestPath(points[2 * k], points[2 * k + 1]);
    rows[0].query_ms.push_back(Ms(t0));
    if (!r.ok()) continue;
    ++rows[0].found;
    rows[0].admissible += index.IsAdmissible(r.waypoints);
    graph_len[k] = r.length_m;
    rows[0].ratio.push_back(1.0);
  }
  const fp::PathPlannerKind kinds[] = {fp::PathPlannerKind::kOmplRrtConnect, fp::PathPlannerKind::kOmplPrmStar};
  for (int i = 0; i < 2; ++i) {
    fp::PathPlannerOptions options;
    options.kind = kinds[i];
    options.ompl_time_limit_s = time_limit;
    t0 = Clock::now();
    const auto planner = fp::MakePathPlanner(region, options);
    Row& row = rows[i + 1];
    row.planner = planner->Name();
    row.build_ms = Ms(t0);
    for (std::size_t k = 0; k < pairs; ++k) {
      t0 = Clock::now();
      const fp::PathResult r = planner->ShortestPath(points[2 * k], points[2 * k + 1]);
      row.query_ms.push_back(Ms(t0));
      if (!r.ok()) continue;
      ++row.found;
      row.admissible += index.IsAdmissible(r.waypoints);
      if (graph_len[k] > 0.0) {
        row.ratio.push_back(r.length_m / graph_len[k]);
        row.shorter_than_graph += r.length_m < graph_len[k] - 1e-9;
      }
    }
  }
  const std::string name = path.substr(path.find_last_of('/') + 1);
  Print(name, VertexCount(region), graph, rows, pairs);
  BenchPathLengths(name, graph, index);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t pairs = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 50;
  const double time_limit = argc > 2 ? std::strtod(argv[2], nullptr) : 0.05;
  std::vector<std::string> worlds;
  for (int i = 3; i < argc; ++i) worlds.emplace_back(argv[i]);
  if (worlds.empty()) {
    const std::string dir = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/";
    worlds = {dir + "50041193.world", dir + "50023964.world", dir + "0510034691_Layout1.world"};
  }
  if (pairs == 0 || !(time_limit > 0.0)) {
    std::fprintf(stderr, "usage: path_planner_bench [PAIRS>0] [OMPL_TIME_LIMIT_S>0] [WORLD...]\n");
    return 2;
  }
  std::printf("robot radius %.2f m, margin 0.05 m, %zu pairs, OMPL time limit %.3f s\n\n", kRadius,
              pairs, time_limit);
  std::printf("| world | region vertices | nodes/edges | planner | build ms | query ms median | "
              "query ms p90 | found | admissible | shorter than graph | length/graph median | p90 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& w : worlds) BenchWorld(w, pairs, time_limit);
  return 0;
}
