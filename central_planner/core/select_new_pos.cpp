#include "central_planner/core/select_new_pos.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace fleetmap::planner {
namespace {

std::string RejectSummary(const SampleStats& s, std::size_t edges) {
  std::ostringstream out;
  out << s.drawn << " draws near " << edges << " free edge(s): " << s.outside_safe_region
      << " outside the safe region, " << s.near_wall << " too close to a full edge, "
      << s.edge_not_visible << " not seeing their free edge";
  return out.str();
}

SelectResult Failure(SelectStatus status, std::string reason, const Step1Counts& counts) {
  SelectResult out;
  out.status = status;
  out.reason = std::move(reason);
  SetCounts(counts, out);
  return out;
}

// The order in which the robot visits the m best in glimpse mode: greedy nearest neighbour
// (straight-line distance) from `start`, so that one decision's glimpses form a short tour
// instead of the ranking's zigzag. The ranking itself, and so MAXIMIZE's ties, is unchanged.
std::vector<std::size_t> TourOrder(const std::vector<ScoredCandidate>& best, geometry::Vec2 start) {
  std::vector<std::size_t> order;
  std::vector<bool> visited(best.size(), false);
  while (order.size() < best.size()) {
    std::size_t next = best.size();
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < best.size(); ++i) {
      const double d = (best[i].candidate.pose.Translation() - start).norm();
      if (!visited[i] && (next == best.size() || d < nearest)) {
        next = i;
        nearest = d;
      }
    }
    visited[next] = true;
    order.push_back(next);
    start = best[next].candidate.pose.Translation();
  }
  return order;
}

// Step 2: the perceptual terms for each of the m best, then log T in full.
void AddPerception(const SelectionScene& scene, const SceneIndex& index, const RobotContext& robot,
                   const SelectOptions& options, const GlimpseFn& glimpse,
                   std::vector<ScoredCandidate>& best, double& glimpse_distance) {
  std::vector<BoundaryFeature> features;
  std::vector<std::size_t> order(best.size());
  if (options.mode == PerceptionMode::kPredicted) {
    features = BoundaryFeatures(scene.labelled, options.prediction);
    std::iota(order.begin(), order.end(), std::size_t{0});  // predictions: any order
  } else {
    order = TourOrder(best, robot.pose.Translation());
  }
  for (const std::size_t i : order) {
    ScoredCandidate& c = best[i];
    if (options.mode == PerceptionMode::kPredicted) {
      const PredictedPerception seen =
          PredictPerception(c.candidate.pose, scene.landmarks, features, index.boundary,
                            options.sensor, options.prediction);
      c.terms.p = seen.p;
      c.terms.n_e = seen.NE();
    } else {
      const GlimpseResult seen = glimpse(c.candidate.pose);
      glimpse_distance += std::max(0.0, seen.travelled_m);
      if (!seen.reached) {
        c.score = -std::numeric_limits<double>::infinity();
        continue;
      }
      c.terms.p = seen.p;
      c.terms.n_e = seen.n_e;
    }
    c.score = LogUtility(c.terms, options.utility);
  }
}

// MAXIMIZE(T, L_q) over the step-2 candidates; ties keep the step-1 order.
SelectResult Maximize(const std::vector<ScoredCandidate>& best, const Step1Counts& counts,
                      const SelectOptions& options) {
  const auto winner = std::max_element(
      best.begin(), best.end(),
      [](const ScoredCandidate& a, const ScoredCandidate& b) { return a.score < b.score; });
  if (!std::isfinite(winner->score)) {
    return Failure(SelectStatus::kNoValidCandidate,
                   "no glimpse position of the m best was reached", counts);
  }
  return MakeSelected(*winner, counts, options);
}

}  // namespace

const char* ToString(SelectStatus status) {
  switch (status) {
    case SelectStatus::kSelected:
      return "selected";
    case SelectStatus::kNoFreeEdge:
      return "no_free_edge";
    case SelectStatus::kNoValidCandidate:
      return "no_valid_candidate";
    case SelectStatus::kNoAdmissiblePath:
      return "no_admissible_path";
  }
  return "unknown";
}

const char* ToString(PerceptionMode mode) {
  return mode == PerceptionMode::kGlimpse ? "glimpse" : "predicted";
}

void Validate(const SelectOptions& options) {
  Validate(options.sensor);
  Validate(options.sampler);
  Validate(options.utility);
  Validate(options.prediction);
  if (options.m_best == 0) throw std::invalid_argument("selection: m_best must be >= 1");
  if (options.sampler.d_l_search_m < options.utility.f_min_threshold_m) {
    throw std::invalid_argument(
        "selection: sampler.d_l_search_m must be >= utility.f_min_threshold_m (f_min's t)");
  }
}

void SetCounts(const Step1Counts& counts, SelectResult& out) {
  out.sampled = counts.stats.drawn;
  out.valid = counts.stats.kept;
  out.scored = counts.scored;
  out.unscored = counts.unscored;
}

SelectStatus Step1Outcome(const SelectionScene& scene, const Step1Counts& counts,
                          std::string& reason) {
  if (scene.free_edges.empty()) {
    reason = "no free edge left";
    return SelectStatus::kNoFreeEdge;
  }
  if (counts.stats.kept == 0) {
    reason = "no valid candidate: " + RejectSummary(counts.stats, scene.free_edges.size());
    return SelectStatus::kNoValidCandidate;
  }
  if (counts.scored == 0) {
    reason = "no admissible path to any of " + std::to_string(counts.stats.kept) +
             " valid candidate(s)";
    return SelectStatus::kNoAdmissiblePath;
  }
  return SelectStatus::kSelected;
}

std::vector<ScoredCandidate> TakeWithPaths(const SelectionScene& scene, const RobotContext& robot,
                                           const SelectOptions& options, const RankedFn& next,
                                           std::size_t count) {
  std::vector<ScoredCandidate> out;
  while (out.size() < count) {
    const ScoredCandidate* c = next();
    if (c == nullptr) break;
    ScoredCandidate copy = *c;
    if (AttachPath(scene, robot, options.sensor, options.utility, copy)) {
      out.push_back(std::move(copy));
    }
  }
  return out;
}

SelectResult MakeSelected(const ScoredCandidate& best, const Step1Counts& counts,
                          const SelectOptions& options) {
  SelectResult out;
  out.status = SelectStatus::kSelected;
  out.pose = best.candidate.pose;
  out.terms = best.terms;
  out.log_t = LogUtility(best.terms, options.utility);
  out.score = best.score;
  out.free_edge_id = best.closest_edge_id;
  out.sampled_edge_id = best.candidate.edge_id;
  out.path = best.path;
  SetCounts(counts, out);
  std::ostringstream reason;
  reason << "best of " << out.scored << " scored candidate(s)";
  if (out.unscored > 0) reason << " (" << out.unscored << " more ranked out by their bound)";
  reason << ", log T = " << out.log_t;
  out.reason = reason.str();
  return out;
}

SelectResult SelectNewPos(const SelectionScene& scene, const RobotContext& robot,
                          const SelectOptions& options, Rng& rng, const GlimpseFn& glimpse) {
  Validate(options);
  if (options.mode == PerceptionMode::kGlimpse && !glimpse) {
    throw std::invalid_argument("selection: glimpse mode needs a glimpse callback");
  }
  const SceneIndex index = BuildSceneIndex(scene.explored, scene.full_edges, scene.safe_region);
  Step1Ranking ranking(scene, index, robot, options.sensor, options.sampler, options.utility, rng);
  std::vector<ScoredCandidate> best =
      TakeWithPaths(scene, robot, options, [&ranking] { return ranking.Next(); }, options.m_best);
  std::string reason;
  const SelectStatus step1 = Step1Outcome(scene, ranking.Counts(), reason);
  if (step1 != SelectStatus::kSelected) return Failure(step1, reason, ranking.Counts());
  if (best.empty()) {
    return Failure(SelectStatus::kNoAdmissiblePath,
                   "the planner found no admissible path to any scored candidate",
                   ranking.Counts());
  }
  std::stable_sort(best.begin(), best.end(),
                   [](const ScoredCandidate& a, const ScoredCandidate& b) {
                     return a.log_t_step1 > b.log_t_step1;
                   });
  for (ScoredCandidate& c : best) c.score = c.log_t_step1;
  std::vector<ScoredCandidate> step1_best = best;
  double glimpse_distance = 0.0;
  AddPerception(scene, index, robot, options, glimpse, best, glimpse_distance);
  SelectResult out = Maximize(best, ranking.Counts(), options);
  out.step1_best = std::move(step1_best);
  out.glimpse_distance_m = glimpse_distance;
  return out;
}

}  // namespace fleetmap::planner
