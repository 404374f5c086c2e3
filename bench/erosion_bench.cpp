// The erosion into C_r- (paper section 4) three ways on KTH floor plans (Aydemir et al., IROS
// 2012), while a map grows: one Clipper offset of the whole map (geometry::Offset), the tiled
// erosion from scratch (geometry::ErodeTiled) and the tiled erosion keeping its tiles from the
// last step (geometry::ErosionTiles, as the planner does). The map of step k is the floor's
// reachable free space inside ragged 8 m discs around the first k points of a seeded walk that
// keeps to unexplored space: it grows like an explored map (not through walls: the discs are
// not visibility regions, so the map holds more of the floor sooner). Prints one Markdown row
// per floor; no asserts.
//
// usage: erosion_bench [STEPS=150] [WORLD...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "shared/geometry/polygon_ops.hpp"
#include "shared/geometry/tiled_erosion.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace {

namespace geo = fleetmap::geometry;
using Clock = std::chrono::steady_clock;

constexpr double kRadius = 0.25;
constexpr double kErosion = 0.30;  // robot radius + margin (SafeRegionOptions)
constexpr double kRangeM = 8.0;

double Ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::size_t VertexCount(const geo::MultiPolygon& region) {
  std::size_t n = 0;
  for (const auto& p : region) {
    n += p.outer.size();
    for (const auto& h : p.holes) n += h.size();
  }
  return n;
}

// A ragged disc of 180 vertices, radius up to kRangeM: the shape of a range-limited scan.
geo::Polygon Scan(const geo::Vec2& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(0.0, 0.3);
  geo::Polygon p;
  for (int k = 0; k < 180; ++k) {
    const double a = 2.0 * M_PI * k / 180.0;
    p.outer.push_back(c + (kRangeM - jitter(rng)) * geo::Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

// The next point of the walk: of 20 seeded free points within 6 m, the one farthest from
// every point visited, so that the walk keeps reaching unexplored space.
geo::Vec2 Step(const geo::MultiPolygon& free, const std::vector<geo::Vec2>& visited,
               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  geo::Vec2 best = visited.back();
  double best_gap = -1.0;
  for (int tries = 0, found = 0; tries < 400 && found < 20; ++tries) {
    const geo::Vec2 next = visited.back() + geo::Vec2(u(rng), u(rng));
    if (!geo::Contains(free, next)) continue;
    ++found;
    double gap = std::numeric_limits<double>::infinity();
    for (const geo::Vec2& v : visited) gap = std::min(gap, (v - next).norm());
    if (gap > best_gap) best = next, best_gap = gap;
  }
  return best;
}

void BenchWorld(const std::string& path, int steps) {
  const auto world = fleetmap::world::LoadWorld(path);
  const auto starts = fleetmap::world::PickStartPoses(world, 1, kRadius, 1);
  if (starts.empty()) return void(std::printf("| %s | no start pose |\n", path.c_str()));
  const geo::MultiPolygon free = fleetmap::world::ReachableFreeSpace(world, starts, kRadius);
  std::mt19937_64 rng(1);
  std::vector<geo::Vec2> visited{starts.front().Translation()};
  geo::MultiPolygon seen, map;
  geo::ErosionTiles tiles;
  std::vector<double> offset_ms, cold_ms, warm_ms, recomputed;
  double worst_difference = 0.0;
  for (int k = 0; k < steps; ++k) {
    seen = geo::Union(seen, {Scan(visited.back(), rng)});
    map = geo::Intersection(free, seen);
    auto t0 = Clock::now();
    const geo::MultiPolygon whole = geo::Offset(map, -kErosion);
    offset_ms.push_back(Ms(t0));
    t0 = Clock::now();
    const geo::MultiPolygon cold = geo::ErodeTiled(map, kErosion);
    cold_ms.push_back(Ms(t0));
    t0 = Clock::now();
    const geo::MultiPolygon warm = tiles.Erode(map, kErosion);
    warm_ms.push_back(Ms(t0));
    recomputed.push_back(static_cast<double>(tiles.LastRecomputedTiles()) /
                         static_cast<double>(std::max<std::size_t>(1, tiles.LastBoundaryTiles())));
    if (k % 25 == 0 || k + 1 == steps) {  // the region check is slow; now and then
      const double d =
          geo::Area(geo::Difference(warm, whole)) + geo::Area(geo::Difference(whole, warm));
      worst_difference = std::max(worst_difference, d);
    }
    visited.push_back(Step(free, visited, rng));
  }
  const std::string name = path.substr(path.find_last_of('/') + 1);
  std::printf("| %s | %d | %zu | %.2f | %.2f | %.2f | %.2f | %.0f %% | %.1e |\n", name.c_str(),
              steps, VertexCount(map), Median(offset_ms), Median(cold_ms), Median(warm_ms),
              warm_ms.empty() ? 0.0 : warm_ms.back(), 100.0 * Median(recomputed), worst_difference);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 150;
  std::vector<std::string> worlds;
  for (int i = 2; i < argc; ++i) worlds.emplace_back(argv[i]);
  if (worlds.empty()) {
    const std::string dir = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/";
    worlds = {dir + "0510035343_A_40_1_102.world", dir + "0510032192_A_40_1_203.world",
              dir + "50041193.world"};
  }
  std::printf(
      "| floor | steps | map vertices (last) | Offset median ms | tiled, fresh, median ms "
      "| tiled, kept tiles, median ms | kept tiles, last step ms | tiles recomputed, "
      "median | worst region difference m2 |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& w : worlds) {
    try {
      BenchWorld(w, steps);
    } catch (const std::exception& e) {
      std::printf("| %s | error: %s |\n", w.c_str(), e.what());
    }
  }
  return 0;
}
