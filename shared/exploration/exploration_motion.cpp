// ExplorationRun's SELECT_NEW_POS call, its glimpse callback and R.move (issue 3, section 4):
// the agent commands motions from its estimate (turn onto the next waypoint, drive at most
// max_motion_step_m, turn to the goal heading); the simulated robot executes each command
// from its TRUE pose and reports noisy odometry, which the estimate integrates.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "shared/exploration/decision.hpp"
#include "shared/exploration/exploration_loop.hpp"
#include "shared/exploration/turn_steps.hpp"

namespace fleetmap::exploration {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Where a path from the robot at `here` is planned from (`decision`: ExplorationRun::Decision,
// private to the loop): `here` inside the decision's safe region C_r-, else the decision's
// anchor while the robot still stands where the decision was made (the straight hop to the
// anchor was checked from there only), else `here` (the planner then finds no path).
geometry::Vec2 PlanningStart(const auto& decision, const geometry::Vec2& here) {
  constexpr double kAtOriginM = 1e-6;
  if (geometry::Contains(decision.safe_region, here) || !decision.has_anchor ||
      (here - decision.origin).norm() > kAtOriginM)
    return here;
  return decision.anchor;
}

// `path` with `start` in front unless it already starts there.
std::vector<geometry::Vec2> From(const geometry::Vec2& start, std::vector<geometry::Vec2> path) {
  if (path.empty() || (path.front() - start).norm() > 1e-9) path.insert(path.begin(), start);
  return path;
}

}  // namespace

planner::SelectResult ExplorationRun::Select(Decision& decision) {
  const auto start = Clock::now();
  glimpse_seconds_ = 0.0;
  glimpses_in_decision_ = 0;
  const map::UnionMap& m = map_.union_map();
  BuildDecisionContext(m, {options_.robot_radius_m, DecisionMargin(options_, narrow_)}, decision,
                       narrow_ ? &narrow_memory_ : &decision_memory_);
  planner::SelectResult out;
  if (decision.planner == nullptr) {
    out.status = planner::SelectStatus::kNoValidCandidate;
    out.reason = "the safe region C_r- of the map is empty";
  } else {
    decision.origin = belief_->estimate().Translation();
    decision.has_anchor =
        FindAnchor(decision.safe_region, m.Explored(), belief_->estimate().Translation(),
                   options_.robot_radius_m + options_.margin_m + 0.2, decision.anchor);
    const planner::SelectionScene scene = MakeScene(m, unexplored_.edges(), map_.landmarks(), decision);
    geometry::Pose2 from = belief_->estimate();
    if (decision.has_anchor) from = {decision.anchor.x(), decision.anchor.y(), from.theta};
    const planner::RobotContext robot{from, belief_->gamma(), options_.robot_id};
    const planner::GlimpseFn glimpse = [&](const geometry::Pose2& target) {
      return Glimpse(decision, target);
    };
    out = planner::SelectWithStrategy(options_.strategy, scene, robot, options_.selection,
                                      planner_rng_, glimpse);
  }
  decision_ms_.push_back(1e3 * (Seconds(start) - glimpse_seconds_));
  return out;
}

// One glimpse of the decision's tour (planner::GlimpseFn): from where the robot stands (the
// decision point or the previous glimpse) to `target`, and perceive; the robot stays there, and
// MoveTo re-plans from the last glimpse to the winner.
planner::GlimpseResult ExplorationRun::Glimpse(const Decision& decision,
                                               const geometry::Pose2& target) {
  const auto start = Clock::now();
  planner::GlimpseResult out;
  const geometry::Vec2 here = belief_->estimate().Translation();
  const geometry::Vec2 from = PlanningStart(decision, here);
  const planner::PathResult there = decision.planner->ShortestPath(from, target.Translation());
  if (!there.ok()) {
    out.reached = false;
    glimpse_seconds_ += Seconds(start);
    return out;
  }
  const double before = distance_m_;
  CheckPlannedPath(decision, there.waypoints);
  Drive(From(here, there.waypoints), target.theta);
  const Sensed seen = Sense(true);
  pending_regions_.push_back(seen.region);  // integrated after the decision
  for (const messages::LandmarkObservation& l : seen.region.landmarks)
    out.p.push_back(l.probability);
  out.n_e = seen.region.corners + seen.region.end_points;
  out.travelled_m = distance_m_ - before;
  glimpse_distance_m_ += out.travelled_m;
  ++glimpses_;
  ++glimpses_in_decision_;
  glimpse_seconds_ += Seconds(start);
  return out;
}

void ExplorationRun::MoveTo(const Decision& decision, const planner::SelectResult& selected) {
  std::vector<geometry::Vec2> path = selected.path;
  const geometry::Vec2 here = belief_->estimate().Translation();
  const geometry::Vec2 start = PlanningStart(decision, here);
  // After glimpses the robot stands at the last one: re-plan from there, else go back to where
  // the selected path starts and follow it. Never a straight hop from here to that start: it
  // once ran 35 m through walls (KTH 0510035520, docs/benchmark.md, problem 8).
  if (glimpses_in_decision_ > 0 || path.empty()) {
    path = Replan(decision, start, selected);
    if (path.empty() && glimpses_in_decision_ > 0) return;  // it stays and senses there
  }
  if (path.empty()) path = {start, selected.pose.Translation()};  // counted if not admissible
  CheckPlannedPath(decision, path);
  Drive(From(here, path), selected.pose.theta);
}

std::vector<geometry::Vec2> ExplorationRun::Replan(
    const Decision& decision, const geometry::Vec2& start,
    const planner::SelectResult& selected) const {
  const planner::PathResult direct =
      decision.planner->ShortestPath(start, selected.pose.Translation());
  if (direct.ok()) return direct.waypoints;
  if (selected.path.empty()) return {};
  const planner::PathResult back = decision.planner->ShortestPath(start, selected.path.front());
  if (!back.ok()) return {};
  std::vector<geometry::Vec2> path = back.waypoints;
  path.insert(path.end(), selected.path.begin() + 1, selected.path.end());
  return path;
}

void ExplorationRun::CheckPlannedPath(const Decision& decision,
                                      const std::vector<geometry::Vec2>& path) {
  ++safety_.paths_checked;
  if (!planner::IsAdmissible(decision.safe_region, path)) ++safety_.safe_region_violations;
}

void ExplorationRun::Drive(const std::vector<geometry::Vec2>& path, double goal_heading) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    driven_path_.push_back(path[i]);
    DriveTo(path[i]);
  }
  Turn(goal_heading);
}

void ExplorationRun::DriveTo(const geometry::Vec2& target) {
  // Pieces of at most max_motion_step_m, each re-aimed from the current estimate.
  for (int guard = 0; guard < 10000; ++guard) {
    const geometry::Vec2 delta = target - belief_->estimate().Translation();
    const double remaining = delta.norm();
    if (remaining < 1e-3) return;
    const double heading = std::atan2(delta.y(), delta.x());
    sim::OdometryMotion motion;
    motion.rot1 = geometry::NormalizeAngle(heading - belief_->estimate().theta);
    motion.trans = std::min(remaining, options_.max_motion_step_m);
    Command(motion);
    if (remaining <= options_.max_motion_step_m) return;
  }
}

void ExplorationRun::Turn(double heading) {
  sim::OdometryMotion motion;
  motion.rot1 = geometry::NormalizeAngle(heading - belief_->estimate().theta);
  if (std::abs(motion.rot1) > 1e-6) Command(motion);
}

void ExplorationRun::Command(const sim::OdometryMotion& motion) {
  // Long turns in steps, each followed by a localisation scan (RobotBelief::Localise).
  ExecuteInTurnSteps(
      motion, options_.pipeline.max_turn_per_match_rad,
      [this] { return belief_->estimate().theta; },
      [this](const sim::OdometryMotion& piece) { CommandPiece(piece); });
}

void ExplorationRun::CommandPiece(const sim::OdometryMotion& motion) {
  const TrueMotion m = robot_->Execute(motion);
  belief_->ApplyOdometry(m.reading);
  const geometry::Pose2 before = belief_->estimate();
  const agent::LocalisationResult localised = belief_->Localise(robot_->Perceive().scan);
  if (localised.accepted || localised.relative)  // paper 3.3 between sensing operations
    match_audit_.Record(robot_->true_pose(), before, belief_->estimate());
  distance_m_ += m.distance_m;
  rotation_rad_ += m.rotation_rad;
  robot_->AdvanceClock(m.distance_m / options_.speed_m_per_s);
  if (m.distance_m > 0.0 && !wall_index_->Clear(m.from.Translation(), m.to.Translation()))
    ++safety_.wall_crossings;
  true_trajectory_.push_back(m.to);
  estimated_trajectory_.push_back(belief_->estimate());
}

}  // namespace fleetmap::exploration
