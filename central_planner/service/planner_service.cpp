#include "central_planner/service/planner_service.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "central_planner/core/strategies.hpp"
#include "central_planner/service/fleet_assignment.hpp"
#include "shared/exploration/decision_context.hpp"
#include "shared/exploration/free_edge_report.hpp"

namespace fleetmap::planner {

namespace {

constexpr std::uint64_t kPlannerStream = 31;
constexpr std::uint64_t kReportStream = 32;

double MsSince(std::chrono::steady_clock::time_point start) {
  return 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

exploration::UnexploredEdgesOptions EdgeOptions(const exploration::ExplorationOptions& o) {
  return {o.max_edge_attempts, o.attempt_radius_m, o.edge_change_m};
}

}  // namespace

void Validate(const PlannerServiceOptions& options) {
  exploration::Validate(options.exploration);
  Validate(options.exploration.selection);
  if (options.exploration.strategy == Strategy::kPaperGlimpse)
    throw std::invalid_argument(
        "planner: strategy paper_glimpse needs the in-process loop (fleetmap explore); the "
        "service supports paper_predicted, nearest_frontier and gain_minus_distance");
  if (options.expected_robots == 0)
    throw std::invalid_argument("planner: expected_robots must be >= 1");
  if (!(options.own_edge_tolerance_m >= 0.0))
    throw std::invalid_argument("planner: own_edge_tolerance_m must be >= 0");
}

PlannerService::PlannerService(PlannerServiceOptions options)
    : options_(std::move(options)),
      map_(options_.exploration.map),
      unexplored_(EdgeOptions(options_.exploration)),
      rng_(MakeRng(options_.exploration.seed, kPlannerStream)) {
  Validate(options_);
}

FleetRobot& PlannerService::Robot(std::uint32_t id) {
  FleetRobot& robot = robots_[id];
  robot.id = id;
  return robot;
}

void PlannerService::OnRegion(const messages::VisibilityRegion& region, std::uint64_t source) {
  JournalEvent event;
  event.kind = JournalKind::kRegion;
  event.region = region;
  event.source = source;
  Emit(std::move(event));
  FleetRobot& robot = Robot(region.robot_id);
  if (robot.lost) {
    robot.lost = false;
    ++robots_returned_;
  }
  std::uint64_t& from_source = sources_[{region.robot_id, source}];
  from_source = std::max(from_source, region.sequence);
  map_.Add(region);
  // Joined now, not batched with later regions: the rounded union depends on how regions are
  // batched, and a journal's replay must join them exactly as the live run did.
  map_.union_map().Flush();
  ++regions_integrated_;
  ++map_version_;
  const std::uint32_t milestone = map_.AddMilestone(region.pose.pose);
  const bool moved = move_ && move_->robot_id == region.robot_id &&
                     region.sequence > move_->sequence_at_assignment;
  if (robot.has_milestone && moved && move_->path.size() >= 2)
    map_.AddRoadmapEdge(robot.milestone, milestone, move_->path);
  robot.milestone = milestone;
  robot.has_milestone = true;
  robot.has_region = true;
  robot.last_region = region.region;
  robot.last_sequence = region.sequence;
  robot.pose = region.pose.pose;
  ++robot.regions;
  if (moved) move_->region_seen = true;
  double fleet_distance = 0.0;
  for (const auto& [id, r] : robots_) fleet_distance += r.odometry_distance_m;
  regions_.push_back({region.robot_id, region.sequence, region.pose.pose, region.region,
                      fleet_distance});
  CompleteMoveIfDone();
}

void PlannerService::OnRobotLost(std::uint32_t robot_id) {
  const auto it = robots_.find(robot_id);
  if (it == robots_.end() || it->second.lost) return;
  it->second.lost = true;
  ++robots_lost_;
  JournalEvent event;
  event.kind = JournalKind::kRobotLost;
  event.robot_id = robot_id;
  Emit(std::move(event));
  if (move_ && move_->robot_id == robot_id) move_.reset();  // counted as an attempt already
}

void PlannerService::OnState(const messages::RobotState& state) {
  FleetRobot& robot = Robot(state.robot_id);
  const bool for_move = move_ && move_->robot_id == state.robot_id &&
                        move_->goal_id == state.goal_id &&
                        (state.mode == messages::RobotMode::kArrived ||
                         state.mode == messages::RobotMode::kFailed);
  if (robot.lost || for_move) {
    JournalEvent event;
    event.kind = JournalKind::kState;
    event.state = state;
    Emit(std::move(event));
  }
  if (robot.lost) {
    robot.lost = false;
    ++robots_returned_;
  }
  robot.pose = state.pose.pose;
  robot.gamma = state.uncertainty;
  robot.odometry_distance_m = state.odometry_distance_m;
  robot.mode = state.mode;
  robot.has_state = true;
  if (!move_ || move_->robot_id != state.robot_id || move_->goal_id != state.goal_id) return;
  if (state.mode == messages::RobotMode::kArrived) move_->arrived = true;
  if (state.mode == messages::RobotMode::kFailed) {
    move_.reset();  // the attempt was counted when the goal was chosen
    return;
  }
  CompleteMoveIfDone();
}

void PlannerService::CompleteMoveIfDone() {
  if (move_ && move_->arrived && move_->region_seen) move_.reset();
}

std::optional<std::uint32_t> PlannerService::moving_robot() const {
  if (!move_) return std::nullopt;
  return move_->robot_id;
}

std::vector<geometry::Pose2> PlannerService::FleetPoses() const {
  std::vector<geometry::Pose2> active, known;
  for (const auto& [id, robot] : robots_) {
    known.push_back(robot.pose);
    if (robot.Active()) active.push_back(robot.pose);
  }
  return active.empty() ? known : active;
}

std::size_t PlannerService::active_robots() const {
  std::size_t active = 0;
  for (const auto& [id, robot] : robots_) active += robot.Active() ? 1 : 0;
  return active;
}

std::optional<messages::GoalAssignment> PlannerService::Decide() {
  if (outcome_ != exploration::Outcome::kRunning || move_) return std::nullopt;
  const std::size_t active = active_robots();
  if (active == 0 || (decisions_.empty() && active < options_.expected_robots))
    return std::nullopt;
  if (resyncing_) {
    resyncing_ = std::any_of(robots_.begin(), robots_.end(), [](const auto& entry) {
      return !entry.second.has_state && !entry.second.lost;
    });
    if (resyncing_) return std::nullopt;
  }
  if (options_.map_only) {
    const bool all_done = std::all_of(robots_.begin(), robots_.end(), [](const auto& entry) {
      return !entry.second.Active() || entry.second.mode == messages::RobotMode::kDone;
    });
    if (all_done) Finish(exploration::Outcome::kOk, "map only: every robot is done");
    return std::nullopt;
  }
  if (decisions_.size() >= options_.exploration.max_steps) {
    Finish(exploration::Outcome::kNok, "max_steps reached (" +
                                           std::to_string(options_.exploration.max_steps) + ")");
    return std::nullopt;
  }
  DecisionRecord record;
  attempt_.reset();
  const auto start = std::chrono::steady_clock::now();
  std::optional<messages::GoalAssignment> out = Select(record);
  record.decision_ms = MsSince(start);
  record.regions = regions_integrated_;
  if (out) {
    decisions_.push_back(record);
    JournalEvent event;
    event.kind = JournalKind::kAssignment;
    event.assignment = *out;
    event.own_region = record.own_region;
    event.decision_ms = record.decision_ms;
    event.free_edges = record.free_edges;
    event.has_attempt = attempt_.has_value();
    if (attempt_) {
      event.midpoint = attempt_->midpoint;
      event.attempt_length_m = attempt_->length_m;
    }
    Emit(std::move(event));
  }
  return out;
}

void PlannerService::StartMove(const messages::GoalAssignment& goal) {
  const FleetRobot& robot = Robot(goal.robot_id);
  move_ = Move{robot.id, goal.goal_id, robot.last_sequence, goal.path, false, false, goal};
  // A turn-around goal (TurnAroundGoal), live or replayed from the journal.
  if (goal.path.size() == 1 && goal.path.front() == goal.goal.Translation())
    turned_around_at_.push_back(goal.goal.Translation());
  last_mover_ = robot.id;
  next_goal_id_ = std::max(next_goal_id_, goal.goal_id + 1);
}

std::optional<messages::GoalAssignment> PlannerService::CurrentAssignment() const {
  if (!move_) return std::nullopt;
  return move_->assignment;
}

void PlannerService::Emit(JournalEvent event) {
  if (!replaying_) journal_.push_back(std::move(event));
}

std::vector<JournalEvent> PlannerService::TakeJournalEvents() {
  std::vector<JournalEvent> out;
  out.swap(journal_);
  return out;
}

void PlannerService::Replay(const JournalEvent& event) {
  replaying_ = true;
  switch (event.kind) {
    case JournalKind::kRegion:
      OnRegion(event.region, event.source);
      break;
    case JournalKind::kState:
      OnState(event.state);
      break;
    case JournalKind::kRobotLost:
      OnRobotLost(event.robot_id);
      break;
    case JournalKind::kUnobservable:
      unexplored_.MarkUnobservable(event.midpoint);
      break;
    case JournalKind::kFinished:
      if (outcome_ == exploration::Outcome::kRunning) Finish(event.outcome, event.reason);
      break;
    case JournalKind::kAssignment: {
      if (event.has_attempt) unexplored_.CountAttemptAt({event.midpoint, event.attempt_length_m});
      StartMove(event.assignment);
      DecisionRecord record;
      record.robot_id = event.assignment.robot_id;
      record.goal_id = event.assignment.goal_id;
      record.regions = regions_integrated_;
      record.free_edges = event.free_edges;
      record.decision_ms = event.decision_ms;
      record.own_region = event.own_region;
      record.selection = "selected (journal)";
      decisions_.push_back(record);
      break;
    }
  }
  replaying_ = false;
}

bool PlannerService::Integrated(std::uint32_t robot_id, std::uint64_t source,
                                std::uint64_t sequence) const {
  const auto it = sources_.find({robot_id, source});
  return it != sources_.end() && sequence <= it->second;
}

PlannerServiceState PlannerService::State() const {
  PlannerServiceState out;
  out.map = map_.State();
  out.unexplored = unexplored_.State();
  for (const auto& [id, robot] : robots_) out.robots.push_back(robot);
  out.move = move_;
  out.last_mover = last_mover_;
  out.next_goal_id = next_goal_id_;
  out.regions_integrated = regions_integrated_;
  out.map_version = map_version_;
  out.safe_region_violations = safe_region_violations_;
  out.robots_lost = robots_lost_;
  out.robots_returned = robots_returned_;
  out.decisions = decisions_;
  out.regions = regions_;
  for (const auto& [key, sequence] : sources_) out.sources.push_back({key.first, key.second, sequence});
  out.outcome = outcome_;
  out.reason = reason_;
  return out;
}

void PlannerService::Restore(const PlannerServiceState& state) {
  map_ = exploration::ExplorationMap::FromState(options_.exploration.map, {}, state.map);
  unexplored_.Restore(state.unexplored);
  robots_.clear();
  for (const FleetRobot& robot : state.robots) robots_[robot.id] = robot;
  if (state.move && !robots_.contains(state.move->robot_id))
    throw std::invalid_argument("planner state: the move in progress names an unknown robot");
  move_ = state.move;
  last_mover_ = state.last_mover;
  next_goal_id_ = state.next_goal_id;
  regions_integrated_ = state.regions_integrated;
  map_version_ = state.map_version;
  safe_region_violations_ = state.safe_region_violations;
  robots_lost_ = state.robots_lost;
  robots_returned_ = state.robots_returned;
  decisions_ = state.decisions;
  regions_ = state.regions;
  sources_.clear();
  for (const SourceSequence& s : state.sources) sources_[{s.robot_id, s.source}] = s.sequence;
  if (state.outcome != exploration::Outcome::kRunning) {
    replaying_ = true;
    Finish(state.outcome, state.reason);  // recomputes the termination report
    replaying_ = false;
  }
}

void PlannerService::EndReplay() {
  unexplored_.Update(map_.union_map().FreeEdges());
  for (auto& [id, robot] : robots_) robot.has_state = false;
  resyncing_ = !robots_.empty();
}

void PlannerService::Finish(exploration::Outcome outcome, std::string reason, bool journal) {
  outcome_ = outcome;
  reason_ = std::move(reason);
  if (journal) {
    JournalEvent event;
    event.kind = JournalKind::kFinished;
    event.outcome = outcome_;
    event.reason = reason_;
    Emit(std::move(event));
  }
  Rng rng = MakeRng(options_.exploration.seed, kReportStream);
  report_ = exploration::ReportFreeEdges(map_.union_map(), map_.landmarks(), FleetPoses(),
                                         options_.exploration, rng);
  for (exploration::FreeEdgeReport& r : report_)
    if (r.verdict == exploration::EdgeVerdict::kNotReached &&
        unexplored_.GivenUp({r.midpoint, r.length_m}))
      r.verdict = exploration::EdgeVerdict::kGivenUp;
}

void PlannerService::Abort(std::string reason) {
  if (outcome_ == exploration::Outcome::kRunning)
    Finish(exploration::Outcome::kNok, std::move(reason), false);
}

std::vector<messages::GoalAssignment> PlannerService::StopAssignments() {
  std::vector<messages::GoalAssignment> out;
  for (const auto& [id, robot] : robots_) {
    messages::GoalAssignment stop;
    stop.robot_id = id;
    stop.goal_id = next_goal_id_++;
    stop.goal = robot.pose;
    stop.kind = messages::GoalKind::kStop;
    out.push_back(stop);
  }
  return out;
}

}  // namespace fleetmap::planner
