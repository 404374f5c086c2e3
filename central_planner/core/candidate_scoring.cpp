#include "central_planner/core/candidate_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fleetmap::planner {
namespace {

// The direction of the last segment longer than 1 mm, or `fallback`.
double ArrivalHeading(const std::vector<geometry::Vec2>& path, double fallback) {
  for (std::size_t i = path.size(); i-- > 1;) {
    const geometry::Vec2 d = path[i] - path[i - 1];
    if (d.norm() > 1e-3) return std::atan2(d.y(), d.x());
  }
  return fallback;
}

// The terms known from where the robot stands, with the straight line for theta (the path
// itself comes only for the few candidates that go on, AttachPath).
ScoredCandidate Step1Terms(const SelectionScene& scene, const FreeEdgeIndex& free_edges,
                           const RobotContext& robot, const SensorModel& sensor,
                           const Candidate& c, double s) {
  ScoredCandidate out;
  out.candidate = c;
  out.terms.s = s;
  const auto closest = free_edges.Closest(c.pose.Translation());
  const std::size_t edge = closest ? closest->index : c.edge_index;
  out.terms.s_v = closest ? closest->distance_m : 0.0;
  out.terms.l_v = scene.free_edges[edge].length_m;
  out.closest_edge_id = scene.free_edges[edge].id;
  const std::vector<geometry::Vec2> line{robot.pose.Translation(), c.pose.Translation()};
  if (sensor.IsOmnidirectional()) {
    out.candidate.pose.theta = ArrivalHeading(line, robot.pose.theta);
  }
  out.terms.theta = PathRotation(robot.pose, line, GoalHeading(sensor, c));
  out.terms.gamma = robot.gamma;
  out.terms.d_l = c.d_l;
  return out;
}

}  // namespace

FreeEdgeIndex::FreeEdgeIndex(const std::vector<map::FreeEdge>& edges) {
  std::vector<geometry::Segment> segments;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto& chain = edges[i].chain;
    if (chain.size() < 2) continue;
    for (std::size_t k = 1; k < chain.size(); ++k) {
      segments.push_back({chain[k - 1], chain[k]});
      owner_.push_back(i);
    }
  }
  if (!segments.empty()) segments_.emplace(std::move(segments), 1.0);
}

std::optional<ClosestEdge> FreeEdgeIndex::Closest(const geometry::Vec2& p) const {
  if (!segments_) return std::nullopt;
  const auto better = [](const ClosestEdge& a, const std::optional<ClosestEdge>& b) {
    return !b || a.distance_m < b->distance_m ||
           (a.distance_m == b->distance_m && a.index < b->index);
  };
  // A segment outside the square of half-width r around p is farther than r: a nearest one
  // found within r is the nearest of all.
  for (const double r : {2.0, 8.0, 32.0}) {
    std::optional<ClosestEdge> best;
    const geometry::Box2 box{p - geometry::Vec2(r, r), p + geometry::Vec2(r, r)};
    for (std::uint32_t k : segments_->Query(box)) {
      const ClosestEdge c{owner_[k], geometry::DistanceToSegment(p, segments_->Segments()[k])};
      if (better(c, best)) best = c;
    }
    if (best && best->distance_m <= r) return best;
  }
  std::optional<ClosestEdge> best;
  for (std::size_t k = 0; k < owner_.size(); ++k) {
    const ClosestEdge c{owner_[k], geometry::DistanceToSegment(p, segments_->Segments()[k])};
    if (better(c, best)) best = c;
  }
  return best;
}

std::optional<double> GoalHeading(const SensorModel& sensor, const Candidate& candidate) {
  if (sensor.IsOmnidirectional()) return std::nullopt;
  const geometry::Vec2 d = candidate.target - candidate.pose.Translation();
  return std::atan2(d.y(), d.x());
}

Step1Ranking::Step1Ranking(const SelectionScene& scene, const SceneIndex& index,
                           const RobotContext& robot, const SensorModel& sensor,
                           const SamplerOptions& sampler, const UtilityOptions& utility, Rng& rng)
    : scene_(scene), utility_(utility), from_(robot.pose.Translation()) {
  Validate(utility);
  if (!std::isfinite(robot.gamma) || robot.gamma < 0.0) {
    throw std::invalid_argument("selection: robot gamma must be finite and >= 0");
  }
  SampleResult samples = SampleCandidates(scene, index, sensor, sampler, rng);
  counts_.stats = samples.stats;
  const FreeEdgeIndex free_edges(scene.free_edges);
  // The straight line, shortened by a relative 1e-9 so that rounding in a path's length (a
  // path through a node on the line) cannot make the bound fall below the true score.
  constexpr double kShorter = 1.0 - 1e-9;
  for (const Candidate& c : samples.candidates) {
    const double line = (c.pose.Translation() - from_).norm();
    all_.push_back(Step1Terms(scene, free_edges, robot, sensor, c, line * kShorter));
    bound_.push_back(LogUtilityStep1(all_.back().terms, utility));
  }
  by_bound_.resize(all_.size());
  for (std::size_t i = 0; i < by_bound_.size(); ++i) by_bound_[i] = i;
  std::stable_sort(by_bound_.begin(), by_bound_.end(),
                   [this](std::size_t a, std::size_t b) { return bound_[a] > bound_[b]; });
}

// The ranking's order: higher score first, then sampling order.
bool Step1Ranking::Precedes(std::size_t a, double score_a, std::size_t b, double score_b) const {
  return score_a > score_b || (score_a == score_b && a < b);
}

bool Step1Ranking::ScoredAfter(std::size_t a, std::size_t b) const {
  return Precedes(b, all_[b].log_t_step1, a, all_[a].log_t_step1);
}

void Step1Ranking::Score(std::size_t i) {
  const double s = lengths_->Length(all_[i].candidate.pose.Translation());
  if (!std::isfinite(s) || s < 0.0) {
    ++counts_.unreachable;
    return;
  }
  ScoredCandidate& c = all_[i];
  c.terms.s = s;
  c.log_t_step1 = LogUtilityStep1(c.terms, utility_);
  c.score = c.log_t_step1;
  ++counts_.scored;
  scored_.push_back(i);
  std::push_heap(scored_.begin(), scored_.end(),
                 [this](std::size_t a, std::size_t b) { return ScoredAfter(a, b); });
}

const ScoredCandidate* Step1Ranking::Next() {
  if (!lengths_ && !all_.empty()) lengths_ = scene_.planner.LengthsFrom(from_);
  // A candidate without a length can come before the best scored one only if its bound does.
  while (next_unscored_ < by_bound_.size()) {
    const std::size_t u = by_bound_[next_unscored_];
    if (!scored_.empty() &&
        !Precedes(u, bound_[u], scored_.front(), all_[scored_.front()].log_t_step1))
      break;
    ++next_unscored_;
    Score(u);
  }
  if (scored_.empty()) return nullptr;
  std::pop_heap(scored_.begin(), scored_.end(),
                [this](std::size_t a, std::size_t b) { return ScoredAfter(a, b); });
  const std::size_t best = scored_.back();
  scored_.pop_back();
  return &all_[best];
}

Step1Counts Step1Ranking::Counts() const {
  Step1Counts out = counts_;
  out.unscored = all_.size() - next_unscored_;
  return out;
}

GeometricScoring ScoreGeometric(const SelectionScene& scene, const SceneIndex& index,
                                const RobotContext& robot, const SensorModel& sensor,
                                const SamplerOptions& sampler, const UtilityOptions& utility,
                                Rng& rng) {
  Step1Ranking ranking(scene, index, robot, sensor, sampler, utility, rng);
  GeometricScoring out;
  while (const ScoredCandidate* c = ranking.Next()) out.candidates.push_back(*c);
  out.counts = ranking.Counts();
  return out;
}

bool AttachPath(const SelectionScene& scene, const RobotContext& robot, const SensorModel& sensor,
                const UtilityOptions& utility, ScoredCandidate& candidate) {
  const PathResult path =
      scene.planner.ShortestPath(robot.pose.Translation(), candidate.candidate.pose.Translation());
  if (!path.ok() || path.waypoints.empty()) return false;
  candidate.path = path.waypoints;
  candidate.terms.s = path.length_m;
  if (sensor.IsOmnidirectional()) {
    candidate.candidate.pose.theta = ArrivalHeading(path.waypoints, robot.pose.theta);
  }
  candidate.terms.theta =
      PathRotation(robot.pose, path.waypoints, GoalHeading(sensor, candidate.candidate));
  candidate.log_t_step1 = LogUtilityStep1(candidate.terms, utility);
  return true;
}

}  // namespace fleetmap::planner
