#include "central_planner/core/strategies.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "shared/geometry/polygon_ops.hpp"

namespace fleetmap::planner {
namespace {

// The explored map clipped to the box around a group of candidates grown by the range, so
// that every per-candidate intersection works on a small polygon.
geometry::MultiPolygon ClipAround(const geometry::MultiPolygon& explored,
                                  const std::vector<const ScoredCandidate*>& group, double range) {
  geometry::Box2 box = geometry::Box2::Empty();
  for (const ScoredCandidate* c : group) box.Expand(c->candidate.pose.Translation());
  const geometry::Vec2 grow(range + 0.1, range + 0.1);
  const geometry::Vec2 lo = box.min - grow;
  const geometry::Vec2 hi = box.max + grow;
  const geometry::Polygon rect{{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, {}};
  return geometry::Intersection(explored, {rect});
}

// Scores every candidate with the baseline (greater is better).
void ScoreBaseline(Strategy strategy, const SelectionScene& scene, const StrategyOptions& options,
                   std::vector<ScoredCandidate>& candidates) {
  if (strategy == Strategy::kNearestFrontier) {
    for (ScoredCandidate& c : candidates) c.score = -c.terms.s;
    return;
  }
  std::map<std::size_t, std::vector<ScoredCandidate*>> by_edge;
  for (ScoredCandidate& c : candidates) by_edge[c.candidate.edge_index].push_back(&c);
  for (auto& [edge, group] : by_edge) {
    const std::vector<const ScoredCandidate*> view(group.begin(), group.end());
    const geometry::MultiPolygon local =
        ClipAround(scene.explored, view, options.select.sensor.max_range_m);
    for (ScoredCandidate* c : group) {
      const double area = UnexploredVisibleArea(c->candidate.pose, local, options.select.sensor,
                                                options.disc_segments);
      c->score = area * std::exp(-options.gain_lambda * c->terms.s);
    }
  }
}

SelectResult SelectBaseline(Strategy strategy, const SelectionScene& scene,
                            const RobotContext& robot, const StrategyOptions& options, Rng& rng) {
  const SelectOptions& select = options.select;
  const SceneIndex index = BuildSceneIndex(scene.explored, scene.full_edges, scene.safe_region);
  GeometricScoring scoring =
      ScoreGeometric(scene, index, robot, select.sensor, select.sampler, select.utility, rng);
  std::string reason;
  const SelectStatus step1 = Step1Outcome(scene, scoring.counts, reason);
  if (step1 != SelectStatus::kSelected) {
    SelectResult out;
    out.status = step1;
    out.reason = reason;
    SetCounts(scoring.counts, out);
    return out;
  }
  std::vector<ScoredCandidate> ranked = scoring.candidates;
  ScoreBaseline(strategy, scene, options, ranked);
  std::stable_sort(
      ranked.begin(), ranked.end(),
      [](const ScoredCandidate& a, const ScoredCandidate& b) { return a.score > b.score; });
  std::size_t next = 0;
  const RankedFn in_order = [&ranked, &next]() -> const ScoredCandidate* {
    return next < ranked.size() ? &ranked[next++] : nullptr;
  };
  std::vector<ScoredCandidate> best = TakeWithPaths(scene, robot, select, in_order, 1);
  if (best.empty()) {
    SelectResult out;
    out.status = SelectStatus::kNoAdmissiblePath;
    out.reason = "the planner found no admissible path to any scored candidate";
    SetCounts(scoring.counts, out);
    return out;
  }
  ScoreBaseline(strategy, scene, options, best);  // with the planned path's length
  return MakeSelected(best.front(), scoring.counts, select);
}

}  // namespace

const char* ToString(Strategy strategy) {
  switch (strategy) {
    case Strategy::kPaperGlimpse:
      return "paper_glimpse";
    case Strategy::kPaperPredicted:
      return "paper_predicted";
    case Strategy::kNearestFrontier:
      return "nearest_frontier";
    case Strategy::kGainMinusDistance:
      return "gain_minus_distance";
  }
  return "unknown";
}

std::optional<Strategy> ParseStrategy(const std::string& name) {
  for (Strategy s : {Strategy::kPaperGlimpse, Strategy::kPaperPredicted, Strategy::kNearestFrontier,
                     Strategy::kGainMinusDistance}) {
    if (name == ToString(s)) return s;
  }
  return std::nullopt;
}

void Validate(const StrategyOptions& options) {
  Validate(options.select);
  if (!std::isfinite(options.gain_lambda) || options.gain_lambda < 0.0) {
    throw std::invalid_argument("strategy: gain_lambda must be finite and >= 0");
  }
  if (options.disc_segments < 8) {
    throw std::invalid_argument("strategy: disc_segments must be >= 8");
  }
}

geometry::Polygon SensorFootprint(const geometry::Pose2& pose, const SensorModel& sensor,
                                  std::size_t disc_segments) {
  Validate(sensor);
  const geometry::Vec2 c = pose.Translation();
  const double r = sensor.max_range_m;
  geometry::Polygon out;
  if (sensor.IsOmnidirectional()) {
    for (std::size_t i = 0; i < disc_segments; ++i) {
      const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / disc_segments;
      out.outer.push_back(c + r * geometry::Vec2(std::cos(a), std::sin(a)));
    }
    return out;
  }
  const auto steps = static_cast<std::size_t>(
      std::ceil(static_cast<double>(disc_segments) * sensor.fov_rad / (2.0 * std::numbers::pi)));
  const std::size_t n = std::max<std::size_t>(steps, 2);
  out.outer.push_back(c);
  for (std::size_t i = 0; i <= n; ++i) {
    const double a = pose.theta - 0.5 * sensor.fov_rad + sensor.fov_rad * i / n;
    out.outer.push_back(c + r * geometry::Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

double UnexploredVisibleArea(const geometry::Pose2& pose, const geometry::MultiPolygon& explored,
                             const SensorModel& sensor, std::size_t disc_segments) {
  const geometry::MultiPolygon footprint{SensorFootprint(pose, sensor, disc_segments)};
  const double seen = geometry::Area(geometry::Intersection(footprint, explored));
  return std::max(0.0, geometry::Area(footprint) - seen);
}

SelectResult SelectWithStrategy(Strategy strategy, const SelectionScene& scene,
                                const RobotContext& robot, const StrategyOptions& options, Rng& rng,
                                const GlimpseFn& glimpse) {
  Validate(options);
  if (strategy == Strategy::kPaperGlimpse || strategy == Strategy::kPaperPredicted) {
    SelectOptions select = options.select;
    select.mode =
        strategy == Strategy::kPaperGlimpse ? PerceptionMode::kGlimpse : PerceptionMode::kPredicted;
    return SelectNewPos(scene, robot, select, rng, glimpse);
  }
  return SelectBaseline(strategy, scene, robot, options, rng);
}

}  // namespace fleetmap::planner
