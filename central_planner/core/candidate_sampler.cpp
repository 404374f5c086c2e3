#include "central_planner/core/candidate_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "central_planner/core/option_checks.hpp"

namespace fleetmap::planner {
namespace {

constexpr const char* kOwner = "sampler";

// The chain with cumulative arc lengths and, per segment, the sign of the normal that points
// into the explored region (+1: left of the chain's direction).
struct ChainFrame {
  std::vector<double> cumulative;  // cumulative[i] = arc length at chain[i]
  std::vector<double> inward_sign;
  double length = 0.0;
};

geometry::Vec2 LeftNormal(const geometry::Vec2& a, const geometry::Vec2& b) {
  const geometry::Vec2 t = (b - a).normalized();
  return {-t.y(), t.x()};
}

ChainFrame MakeFrame(const std::vector<geometry::Vec2>& chain, const RegionIndex& explored) {
  constexpr double kProbeM = 0.02;
  ChainFrame frame;
  frame.cumulative.push_back(0.0);
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const double len = (chain[i] - chain[i - 1]).norm();
    frame.length += len;
    frame.cumulative.push_back(frame.length);
    double sign = 1.0;
    if (len > 0.0) {
      const geometry::Vec2 mid = 0.5 * (chain[i] + chain[i - 1]);
      const geometry::Vec2 n = LeftNormal(chain[i - 1], chain[i]);
      if (!explored.Contains(mid + kProbeM * n) && explored.Contains(mid - kProbeM * n)) {
        sign = -1.0;
      }
    }
    frame.inward_sign.push_back(sign);
  }
  return frame;
}

// The closest point of the chain to p.
geometry::Vec2 ClosestOnChain(const std::vector<geometry::Vec2>& chain, const geometry::Vec2& p) {
  geometry::Vec2 best = chain.front();
  double best_d = (p - best).norm();
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const geometry::Vec2 q = geometry::ClosestPointOnSegment(p, {chain[i - 1], chain[i]});
    const double d = (p - q).norm();
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

// The first of the targets that the position sees within range, if any.
std::optional<geometry::Vec2> VisibleTarget(const geometry::Vec2& p,
                                            const std::vector<geometry::Vec2>& targets,
                                            const SceneIndex& index, const SensorModel& sensor,
                                            double tolerance) {
  for (const geometry::Vec2& t : targets) {
    if ((t - p).norm() > sensor.max_range_m) continue;
    if (index.boundary.Clear(p, PullBack(p, t, tolerance))) return t;
  }
  return std::nullopt;
}

// One draw: a point `base` uniform along the chain and the position `p` at a uniform
// distance in the band from it, on the explored side.
struct BandDraw {
  geometry::Vec2 base;
  geometry::Vec2 p;
};

BandDraw DrawInBand(const std::vector<geometry::Vec2>& chain, const ChainFrame& frame,
                    const SamplerOptions& options, Rng& rng) {
  const double u = Uniform01(rng) * frame.length;
  const double offset =
      options.band_min_m + Uniform01(rng) * (options.band_max_m - options.band_min_m);
  std::size_t k = 1;
  while (k + 1 < chain.size() && frame.cumulative[k] < u) ++k;
  const geometry::Vec2 a = chain[k - 1];
  const geometry::Vec2 b = chain[k];
  const double seg = frame.cumulative[k] - frame.cumulative[k - 1];
  if (!(seg > 0.0)) return {a, a};
  const double along = std::clamp((u - frame.cumulative[k - 1]) / seg, 0.0, 1.0);
  const geometry::Vec2 base = a + (b - a) * along;
  return {base, base + frame.inward_sign[k - 1] * offset * LeftNormal(a, b)};
}

// RDN_SAMPLE's tests on one draw, counting the rejections.
std::optional<Candidate> TestDraw(const SceneIndex& index,
                                  const std::vector<geometry::Vec2>& chain, const BandDraw& d,
                                  const SensorModel& sensor, const SamplerOptions& options,
                                  SampleStats& stats) {
  if (!index.safe.Contains(d.p)) {
    ++stats.outside_safe_region;
    return std::nullopt;
  }
  const double d_l = index.full.Distance(d.p, options.d_l_search_m);
  if (d_l < options.wall_clearance_m) {
    ++stats.near_wall;
    return std::nullopt;
  }
  const auto target = VisibleTarget(d.p, {d.base, ClosestOnChain(chain, d.p)}, index, sensor,
                                    options.sight_tolerance_m);
  if (!target) {
    ++stats.edge_not_visible;
    return std::nullopt;
  }
  const geometry::Vec2 dir = *target - d.p;
  Candidate c;
  c.pose = {d.p.x(), d.p.y(), std::atan2(dir.y(), dir.x())};
  c.target = *target;
  c.d_l = d_l;
  return c;
}

// Up to max_draws_per_edge draws in the band of `edge`, until samples_per_edge are kept;
// returns how many were.
std::size_t DrawForEdge(const SceneIndex& index, const map::FreeEdge& edge,
                        std::size_t edge_index, const ChainFrame& frame,
                        const SensorModel& sensor, const SamplerOptions& options, Rng& rng,
                        SampleResult& out) {
  std::size_t kept = 0;
  for (std::size_t draw = 0; draw < options.max_draws_per_edge && kept < options.samples_per_edge;
       ++draw) {
    ++out.stats.drawn;
    const BandDraw d = DrawInBand(edge.chain, frame, options, rng);
    auto candidate = TestDraw(index, edge.chain, d, sensor, options, out.stats);
    if (!candidate) continue;
    candidate->edge_index = edge_index;
    candidate->edge_id = edge.id;
    out.candidates.push_back(*candidate);
    ++out.stats.kept;
    ++kept;
  }
  return kept;
}

}  // namespace

void Validate(const SamplerOptions& options) {
  if (options.max_draws_per_edge < options.samples_per_edge) {
    throw std::invalid_argument("sampler: max_draws_per_edge must be >= samples_per_edge");
  }
  RequireNonNegative(kOwner, options.band_min_m, "band_min_m");
  RequireNonNegative(kOwner, options.band_max_m, "band_max_m");
  if (options.band_max_m < options.band_min_m) {
    throw std::invalid_argument("sampler: band_max_m must be >= band_min_m");
  }
  RequireNonNegative(kOwner, options.far_band_max_m, "far_band_max_m");
  RequireNonNegative(kOwner, options.wall_clearance_m, "wall_clearance_m");
  RequireNonNegative(kOwner, options.d_l_search_m, "d_l_search_m");
  if (options.d_l_search_m < options.wall_clearance_m) {
    throw std::invalid_argument("sampler: d_l_search_m must be >= wall_clearance_m");
  }
  RequireNonNegative(kOwner, options.sight_tolerance_m, "sight_tolerance_m");
}

void SampleNearFreeEdge(const SelectionScene& scene, const SceneIndex& index,
                        std::size_t edge_index, const SensorModel& sensor,
                        const SamplerOptions& options, Rng& rng, SampleResult& out) {
  if (edge_index >= scene.free_edges.size()) {
    throw std::invalid_argument("sampler: free edge index out of range");
  }
  Validate(options);
  Validate(sensor);
  const map::FreeEdge& edge = scene.free_edges[edge_index];
  if (edge.chain.size() < 2) return;
  const ChainFrame frame = MakeFrame(edge.chain, index.explored);
  if (!(frame.length > 0.0)) return;
  const std::size_t kept = DrawForEdge(index, edge, edge_index, frame, sensor, options, rng, out);
  if (kept > 0 || !(options.far_band_max_m > options.band_max_m)) return;
  SamplerOptions far = options;
  far.band_min_m = options.band_max_m;
  far.band_max_m = options.far_band_max_m;
  DrawForEdge(index, edge, edge_index, frame, sensor, far, rng, out);
}

SampleResult SampleCandidates(const SelectionScene& scene, const SceneIndex& index,
                              const SensorModel& sensor, const SamplerOptions& options, Rng& rng) {
  Validate(options);
  Validate(sensor);
  SampleResult out;
  for (std::size_t i = 0; i < scene.free_edges.size(); ++i) {
    SampleNearFreeEdge(scene, index, i, sensor, options, rng, out);
  }
  return out;
}

SampleResult SampleCandidates(const SelectionScene& scene, const SensorModel& sensor,
                              const SamplerOptions& options, Rng& rng) {
  const SceneIndex index = BuildSceneIndex(scene.explored, scene.full_edges, scene.safe_region);
  return SampleCandidates(scene, index, sensor, options, rng);
}

}  // namespace fleetmap::planner
