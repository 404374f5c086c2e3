// PlannerService's decision (paper sections 3 and 4): U_f <- ID_UNXP_AREAS(M); OK when empty;
// else the movers ranked by the multi-robot rule (fleet_assignment.hpp) are tried in order with
// SELECT_NEW_POS restricted to their edges; the first valid goal becomes the assignment. When
// nobody gets one, edges for which RDN_SAMPLE keeps no position leave U_f and the decision is
// repeated (unless strict_novalid), or repeated with fresh draws up to selection_retries times,
// else NOVALID -> NOK. Also the map and status messages.
#include <cmath>
#include <numbers>

#include "central_planner/core/strategies.hpp"
#include "central_planner/service/fleet_assignment.hpp"
#include "central_planner/service/planner_service.hpp"
#include "shared/exploration/decision_context.hpp"
#include "shared/exploration/free_edge_report.hpp"

namespace fleetmap::planner {

namespace {

constexpr std::uint64_t kUnobservableStream = 33;

std::vector<geometry::Vec2> From(const geometry::Vec2& start, std::vector<geometry::Vec2> path) {
  if (path.empty() || (path.front() - start).norm() > 1e-9) path.insert(path.begin(), start);
  return path;
}

FleetAssignmentOptions AssignmentOptions(const PlannerServiceOptions& o) {
  FleetAssignmentOptions out;
  out.own_edge_tolerance_m = o.own_edge_tolerance_m;
  out.max_escape_m = o.exploration.robot_radius_m + o.exploration.margin_m + 0.2;
  out.utility = o.exploration.selection.select.utility;
  return out;
}

}  // namespace

std::optional<messages::GoalAssignment> PlannerService::Select(DecisionRecord& record) {
  const exploration::ExplorationOptions& o = options_.exploration;
  const map::UnionMap& m = map_.union_map();
  bool narrow = false;  // this round's C_r- uses o.narrow_margin_m (ExplorationOptions)
  for (std::size_t round = 0, retries = 0;; ++round) {
    const std::vector<map::FreeEdge>& uf = unexplored_.Update(m.FreeEdges());
    record.free_edges = uf.size();
    if (uf.empty()) {
      const std::size_t left = m.FreeEdges().size();
      Finish(exploration::Outcome::kOk,
             left == 0 ? "no free edge left"
                       : "no free edge left to explore (" + std::to_string(left) +
                             " unobservable, unreachable or given up after visits)");
      return std::nullopt;
    }
    exploration::DecisionContext context;
    const double margin = exploration::DecisionMargin(o, narrow);
    exploration::BuildDecisionContext(m, {o.robot_radius_m, margin}, context,
                                      narrow ? &narrow_memory_ : &decision_memory_);
    const FleetAssignmentOptions fleet = AssignmentOptions(options_);
    if (context.planner == nullptr) {
      if (auto turn = TurnAroundGoal(context, fleet.max_escape_m, record)) return turn;
      Finish(exploration::Outcome::kNok, "the safe region C_r- of the map is empty");
      return std::nullopt;
    }
    SelectResult last;
    bool searched = false;  // SELECT_NEW_POS ran for some robot in this round
    for (const MoverChoice& choice : RankMovers(uf, robots_, last_mover_, m, context, fleet)) {
      const FleetRobot& robot = robots_.at(choice.robot_id);
      geometry::Vec2 anchor;
      if (!exploration::FindAnchor(context.safe_region, m.Explored(), robot.pose.Translation(),
                                   fleet.max_escape_m, anchor))
        continue;
      const SelectionScene scene = exploration::MakeScene(m, choice.edges, map_.landmarks(),
                                                          context);
      const RobotContext who{{anchor.x(), anchor.y(), robot.pose.theta}, robot.gamma, robot.id};
      last = SelectWithStrategy(o.strategy, scene, who, o.selection, rng_);
      searched = true;
      if (!last.ok()) continue;
      if (!IsAdmissible(context.safe_region, last.path)) ++safe_region_violations_;
      attempt_ = unexplored_.CountAttempt(last.sampled_edge_id);
      messages::GoalAssignment out;
      out.robot_id = robot.id;
      out.goal_id = next_goal_id_++;
      out.goal = last.pose;
      out.path = From(robot.pose.Translation(), last.path);
      out.free_edge_id = last.sampled_edge_id;
      out.kind = messages::GoalKind::kExplore;
      StartMove(out);
      record.robot_id = robot.id;
      record.goal_id = out.goal_id;
      record.own_region = choice.own_region;
      record.selection = "selected";
      return out;
    }
    if (auto turn = TurnAroundGoal(context, fleet.max_escape_m, record)) return turn;
    if (!narrow && exploration::NarrowMarginApplies(o)) {
      narrow = true;  // the same decision through gaps only the narrow margin opens
      continue;
    }
    if (!o.strict_novalid && (DropUnobservable(uf, round) || retries++ < o.selection_retries ||
                              (searched && LeaveOutAll())))
      continue;
    Finish(exploration::Outcome::kNok, std::string(ToString(last.status)) + ": " + last.reason);
    return std::nullopt;
  }
}

std::optional<messages::GoalAssignment> PlannerService::TurnAroundGoal(
    const exploration::DecisionContext& context, double max_escape_m, DecisionRecord& record) {
  if (options_.exploration.strict_novalid) return std::nullopt;
  const double radius = options_.exploration.attempt_radius_m;
  for (const auto& [id, robot] : robots_) {
    if (robot.lost || !robot.has_state) continue;
    const geometry::Vec2 here = robot.pose.Translation();
    geometry::Vec2 anchor;  // FindAnchor is true as well when `here` lies inside C_r-
    if (exploration::FindAnchor(context.safe_region, map_.union_map().Explored(), here,
                                max_escape_m, anchor))
      continue;
    bool turned_here = false;
    for (const geometry::Vec2& p : turned_around_at_)
      turned_here = turned_here || (p - here).norm() <= radius;
    if (turned_here) continue;
    messages::GoalAssignment out;
    out.robot_id = id;
    out.goal_id = next_goal_id_++;
    out.goal = {here.x(), here.y(), geometry::NormalizeAngle(robot.pose.theta + std::numbers::pi)};
    out.path = {here};
    out.kind = messages::GoalKind::kExplore;
    StartMove(out);
    record.robot_id = id;
    record.goal_id = out.goal_id;
    record.selection = "turn around";
    return out;
  }
  return std::nullopt;
}

bool PlannerService::DropUnobservable(const std::vector<map::FreeEdge>& edges,
                                      std::size_t round) {
  // An edge leaves U_f when no position observes it, or when no robot has an admissible path
  // to any of its positions (seen through a gap, but not reachable).
  Rng rng = MakeRng(options_.exploration.seed,
                    kUnobservableStream + 1 + decisions_.size() * 16 + round);
  bool dropped = false;
  for (const exploration::FreeEdgeReport& r :
       exploration::ClassifyFreeEdges(map_.union_map(), edges, map_.landmarks(), FleetPoses(),
                                      options_.exploration, rng)) {
    if (r.verdict != exploration::EdgeVerdict::kNoValidCandidate &&
        r.verdict != exploration::EdgeVerdict::kUnreachable)
      continue;
    unexplored_.MarkUnobservable(r.midpoint);
    JournalEvent event;
    event.kind = JournalKind::kUnobservable;
    event.midpoint = r.midpoint;
    Emit(std::move(event));
    dropped = true;
  }
  return dropped;
}

bool PlannerService::LeaveOutAll() {
  // SELECT_NEW_POS found nothing in 1 + selection_retries rounds of fresh draws, although
  // DropUnobservable's separate check found a position for some edge: every edge of U_f
  // leaves it, as if RDN_SAMPLE had kept no position for it.
  const std::vector<geometry::Vec2> left = unexplored_.LeaveOutAll();
  for (const geometry::Vec2& midpoint : left) {
    JournalEvent event;
    event.kind = JournalKind::kUnobservable;
    event.midpoint = midpoint;
    Emit(std::move(event));
  }
  return !left.empty();
}

messages::MapUpdate PlannerService::MapMessage(double stamp) const {
  messages::MapUpdate out;
  out.version = map_version_;
  out.stamp = stamp;
  const auto& labelled = map_.union_map().Labelled();
  const auto& owners = map_.union_map().PolygonRobots();
  for (std::size_t i = 0; i < labelled.size(); ++i)
    out.polygons.push_back({labelled[i], i < owners.size() ? owners[i] : 0u});
  out.landmarks = map_.landmarks();
  out.milestones = map_.milestones();
  out.roadmap = map_.RoadmapEdges();
  return out;
}

messages::PlannerStatus PlannerService::Status(double stamp) const {
  messages::PlannerStatus out;
  out.stamp = stamp;
  switch (outcome_) {
    case exploration::Outcome::kOk: out.state = messages::PlannerState::kFinishedOk; break;
    case exploration::Outcome::kNok: out.state = messages::PlannerState::kFinishedNok; break;
    case exploration::Outcome::kRunning:
      out.state = decisions_.empty() && !move_ ? messages::PlannerState::kStarting
                                               : messages::PlannerState::kExploring;
      break;
  }
  out.explored_area_m2 = map_.union_map().ExploredArea();
  out.free_edges_left = static_cast<std::uint32_t>(unexplored_.edges().size());
  out.regions_integrated = static_cast<std::uint32_t>(regions_integrated_);
  out.moving_robot = move_ ? move_->robot_id : 0u;
  out.moving_goal_id = move_ ? move_->goal_id : 0u;
  out.message = reason_;
  for (const auto& [id, robot] : robots_)
    out.robots.push_back({id, robot.last_sequence, static_cast<std::uint32_t>(robot.regions),
                          robot.odometry_distance_m, robot.mode});
  return out;
}

}  // namespace fleetmap::planner
