// Benchmark (not a test): integrating 100/200/500 real-pipeline regions along a KTH route,
// batch (Add all, one query) versus one at a time (Add + FreeEdges per region, as the
// exploration loop does). Prints a Markdown table. Usage: map_union_bench [world] [seed]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "shared/map/union_map.hpp"
#include "tests/unit/map/route_regions.hpp"

namespace {

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fleetmap;
  const char* world = argc > 1 ? argv[1] : "config/worlds/kth/0510034859_A-40.world";
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 7;
  const auto route = map::testing::MakeRouteRegions(world, 500, seed);
  std::printf("| regions | batch ms | one-at-a-time ms | median / max query ms | exact vertices | "
              "vertices | free edges | area m2 |\n|---|---|---|---|---|---|---|---|\n");
  for (std::size_t n : {100u, 200u, 500u}) {
    map::UnionMap batch, single;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) batch.Add(route.regions[i], 1);
    batch.Flush();
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<double> query;
    for (std::size_t i = 0; i < n; ++i) {
      single.Add(route.regions[i], 1);
      const auto q0 = std::chrono::steady_clock::now();
      (void)single.FreeEdges();
      query.push_back(Ms(q0, std::chrono::steady_clock::now()));
    }
    const auto t2 = std::chrono::steady_clock::now();
    std::sort(query.begin(), query.end());
    std::printf("| %zu | %.0f | %.0f | %.1f / %.1f | %zu | %zu / %zu | %zu | %.1f |\n", n,
                Ms(t0, t1), Ms(t1, t2), query[query.size() / 2], query.back(),
                batch.Stats().last_exact_vertices, batch.Stats().vertices,
                single.Stats().vertices, batch.FreeEdges().size(), batch.ExploredArea());
    std::printf("|   | join %.0f, label %.0f, clean %.0f, rebuild %.0f (batch) | join %.0f, "
                "label %.0f, clean %.0f, rebuild %.0f (single) | | | | | |\n",
                batch.Stats().join_ms, batch.Stats().label_ms, batch.Stats().clean_ms,
                batch.Stats().rebuild_ms, single.Stats().join_ms, single.Stats().label_ms,
                single.Stats().clean_ms, single.Stats().rebuild_ms);
  }
  return 0;
}
