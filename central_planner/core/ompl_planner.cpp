#include "central_planner/core/ompl_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <bit>
#include <mutex>
#include <stdexcept>

#include "central_planner/core/segment_inside.hpp"

namespace fleetmap::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using geometry::Vec2;

namespace {

Vec2 ToVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

// OMPL seeds of 32 bits; zero is rejected by ompl::RNG.
std::uint32_t Seed32(std::uint64_t h) {
  const auto s = static_cast<std::uint32_t>(h ^ (h >> 32));
  return s == 0 ? 1u : s;
}

std::uint64_t MixSeed(std::uint64_t seed, const Vec2& from, const Vec2& to) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ull;
  for (double v : {from.x(), from.y(), to.x(), to.y()})
    h = (h ^ std::bit_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ull;
  return h;
}

// The exact motion check: the straight segment between two states lies in the region.
class ExactMotionValidator final : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const RegionIndex& index)
      : ob::MotionValidator(si), index_(index) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return index_.SegmentInside({ToVec(s1), ToVec(s2)});
  }
  // Bisection for the last valid fraction of the motion (the segment is valid up to it).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Vec2 a = ToVec(s1), b = ToVec(s2);
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      (index_.SegmentInside({a, a + mid * (b - a)}) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const RegionIndex& index_;
};

// A uniform sampler whose generator is seeded per query.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's shortcutting simplifier with a generator seeded per query.
class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

void SetUpOmplOnce(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(Seed32(seed));
  });
}

}  // namespace

struct OmplPathPlanner::Impl {
  RegionIndex index;
  OmplPlannerOptions options;
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  mutable std::mutex mutex;
  mutable std::uint32_t query_seed = 1;

  Impl(const geometry::MultiPolygon& region, const OmplPlannerOptions& opts)
      : index(region), options(opts), space(std::make_shared<ob::RealVectorStateSpace>(2)) {
    const geometry::Box2& box = index.Bounds();
    if (index.EdgeCount() == 0 || !(box.Width() > 0.0) || !(box.Height() > 0.0))
      throw std::invalid_argument("OmplPathPlanner: empty or degenerate region");
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, box.min.x());
    bounds.setHigh(0, box.max.x());
    bounds.setLow(1, box.min.y());
    bounds.setHigh(1, box.max.y());
    space->setBounds(bounds);
    space->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(s, query_seed);
    });
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([this](const ob::State* s) { return index.Contains(ToVec(s)); });
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, index));
    si->setup();
  }

  ob::PlannerPtr MakePlanner() const {
    if (options.algorithm == PathPlannerKind::kOmplPrmStar) return std::make_shared<og::PRMstar>(si);
    return std::make_shared<og::RRTConnect>(si);
  }

  ob::PlannerTerminationCondition Termination(const ob::ProblemDefinitionPtr& pdef) const {
    const auto timed = ob::timedPlannerTerminationCondition(options.time_limit_s);
    if (options.algorithm == PathPlannerKind::kOmplPrmStar) return timed;
    return ob::plannerOrTerminationCondition(timed, ob::exactSolnPlannerTerminationCondition(pdef));
  }

  // Greedy string pulling with the exact test: from each kept waypoint jump to the farthest
  // later one it sees. Keeps the path admissible and never makes it longer.
  std::vector<Vec2> Shortcut(const std::vector<Vec2>& path) const {
    std::vector<Vec2> out{path.front()};
    std::size_t i = 0;
    while (i + 1 < path.size()) {
      std::size_t j = path.size() - 1;
      while (j > i + 1 && !index.SegmentInside({path[i], path[j]})) --j;
      out.push_back(path[j]);
      i = j;
    }
    return out;
  }

  PathResult Solve(const Vec2& from, const Vec2& to) const;
};

PathResult OmplPathPlanner::Impl::Solve(const Vec2& from, const Vec2& to) const {
  PathResult result;
  if (!index.Contains(from)) return result.status = PathStatus::kStartOutside, result;
  if (!index.Contains(to)) return result.status = PathStatus::kGoalOutside, result;
  if (index.SegmentInside({from, to})) {
    result.status = PathStatus::kFound;
    result.waypoints = {from, to};
    result.length_m = (to - from).norm();
    return result;
  }
  std::lock_guard<std::mutex> lock(mutex);
  const std::uint64_t mixed = MixSeed(options.seed, from, to);
  query_seed = Seed32(mixed);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = from.x();
  start[1] = from.y();
  goal[0] = to.x();
  goal[1] = to.y();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, kTouchEpsM);
  ob::PlannerPtr planner = MakePlanner();
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(Termination(pdef));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return result;
  auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  if (!path) return result;
  SeededSimplifier simplifier(si, Seed32(mixed >> 7));
  simplifier.reduceVertices(*path);
  simplifier.shortcutPath(*path);
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) points.push_back(ToVec(path->getState(k)));
  points.front() = from;
  points.back() = to;
  points = Shortcut(points);
  if (!index.IsAdmissible(points)) return result;
  result.status = PathStatus::kFound;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) result.length_m += (points[k + 1] - points[k]).norm();
  result.waypoints = std::move(points);
  return result;
}

OmplPathPlanner::OmplPathPlanner(const geometry::MultiPolygon& safe_region,
                                 const OmplPlannerOptions& options) {
  if (!(options.time_limit_s > 0.0))
    throw std::invalid_argument("OmplPathPlanner: time_limit_s must be positive");
  if (options.algorithm != PathPlannerKind::kOmplRrtConnect &&
      options.algorithm != PathPlannerKind::kOmplPrmStar)
    throw std::invalid_argument("OmplPathPlanner: algorithm must be an OMPL planner kind");
  SetUpOmplOnce(options.seed);
  impl_ = std::make_unique<Impl>(safe_region, options);
}

OmplPathPlanner::~OmplPathPlanner() = default;

PathResult OmplPathPlanner::ShortestPath(const Vec2& from, const Vec2& to) const {
  return impl_->Solve(from, to);
}

std::string OmplPathPlanner::Name() const {
  return impl_->options.algorithm == PathPlannerKind::kOmplPrmStar ? "ompl_prm_star"
                                                                    : "ompl_rrt_connect";
}

}  // namespace fleetmap::planner
