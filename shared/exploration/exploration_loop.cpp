#include "shared/exploration/exploration_loop.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "central_planner/core/path_planner.hpp"
#include "shared/exploration/decision.hpp"
#include "shared/exploration/free_edge_report.hpp"
#include "shared/exploration/metrics.hpp"
#include "shared/exploration/sensor_model.hpp"
#include "shared/world/reachable_space.hpp"

namespace fleetmap::exploration {

namespace {

constexpr std::uint64_t kStartStream = 21;
constexpr std::uint64_t kPlannerStream = 22;
constexpr std::uint64_t kReportStream = 23;

geometry::Pose2 StartPose(const world::World& world, const ExplorationOptions& options) {
  if (!world.start_poses.empty()) return world.start_poses.front();
  const auto picked =
      world::PickStartPoses(world, 1, options.robot_radius_m, options.seed ^ kStartStream);
  if (picked.empty()) throw std::invalid_argument("exploration: no free start pose in the world");
  return picked.front();
}

// The planner's model of the sensor (sensor_model.hpp) and the step-2 mode of the strategy.
ExplorationOptions WithSensorModel(ExplorationOptions options, const config::SensorConfig& s) {
  options.selection.select.sensor = PlannerSensorModel(s);
  options.selection.select.mode = options.strategy == planner::Strategy::kPaperGlimpse
                                      ? planner::PerceptionMode::kGlimpse
                                      : planner::PerceptionMode::kPredicted;
  options.pipeline.matching_enabled = options.matching_enabled;
  return options;
}

}  // namespace

ExplorationRun::ExplorationRun(world::World world, config::SensorConfig sensors,
                               ExplorationOptions options)
    : world_(std::move(world)),
      options_(WithSensorModel(std::move(options), sensors)),
      map_(options_.map),
      planner_rng_(MakeRng(options_.seed, kPlannerStream)) {
  Validate(options_);
  planner::Validate(options_.selection);
  unexplored_ = UnexploredEdges(
      {options_.max_edge_attempts, options_.attempt_radius_m, options_.edge_change_m});
  wall_index_ = std::make_unique<planner::SegmentIndex>(world_.Segments(), 1.0);
  const geometry::Pose2 start = StartPose(world_, options_);
  reachable_ = world::ReachableFreeSpace(world_, {start}, options_.robot_radius_m);
  reachable_area_ = geometry::Area(reachable_);
  robot_ = std::make_unique<SimulatedRobot>(world_, sensors, start, options_.seed,
                                            options_.odometry_noise ? options_.odometry_noise_scale
                                                                    : 0.0);
  belief_ = std::make_unique<RobotBelief>(options_.robot_id, sensors, options_.pipeline,
                                          options_.uncertainty, start);
  true_trajectory_.push_back(start);
  estimated_trajectory_.push_back(start);
}

ExplorationRun::~ExplorationRun() = default;

double ExplorationRun::CurrentCoverage() const {
  return Coverage(map_.union_map().Explored(), reachable_, reachable_area_);
}

ExplorationRun::Sensed ExplorationRun::Sense(bool glimpse) {
  const RawPerception raw = robot_->Perceive();
  const BeliefPerception seen = belief_->Perceive(raw);
  if (seen.result.match_accepted)
    match_audit_.Record(robot_->true_pose(), seen.result.odometry_estimate, belief_->estimate());
  Sensed out{seen.result.region, 0};
  sensing_.push_back({robot_->true_pose(), belief_->estimate(), glimpse,
                      seen.result.match_accepted});
  out.milestone = map_.AddMilestone(belief_->estimate());
  if (has_milestone_ && driven_path_.size() >= 2)
    map_.AddRoadmapEdge(last_milestone_, out.milestone, driven_path_);
  driven_path_ = {belief_->estimate().Translation()};
  last_milestone_ = out.milestone;  // glimpses too: the robot goes on from there
  has_milestone_ = true;
  last_region_ = out.region;
  return out;
}

bool ExplorationRun::Decide(StepRecord& record, Decision& decision,
                            planner::SelectResult& selected) {
  narrow_ = false;
  for (std::size_t retries = 0;;) {
    // 3. U_f <- ID_UNXP_AREAS(M).
    record.free_edges = unexplored_.Update(map_.union_map().FreeEdges()).size();
    record.coverage = CurrentCoverage();
    if (record.free_edges == 0) {  // 5. return M, OK
      record.selection = "no free edge";
      const std::size_t left = map_.union_map().FreeEdges().size();
      Finish(Outcome::kOk, left == 0 ? "no free edge left"
                                     : "no free edge left to explore (" + std::to_string(left) +
                                           " unobservable, unreachable or given up after visits)");
      return false;
    }
    // 4a-b. SELECT_NEW_POS; NOVALID -> NOK (after leaving out unobservable edges and retrying).
    decision = Decision{};
    selected = Select(decision);
    record.decision_ms += decision_ms_.back();
    record.selection = selected.ok() ? "selected" : planner::ToString(selected.status);
    if (selected.ok()) return true;
    if (TurnAroundWhenStuck(decision)) continue;
    if (!narrow_ && NarrowMarginApplies(options_)) {
      narrow_ = true;  // the same decision through gaps only the narrow margin opens
      continue;
    }
    if (!options_.strict_novalid &&
        (DropUnobservable() || retries++ < options_.selection_retries ||
         // SELECT_NEW_POS found nothing in every retry, although the separate check kept
         // some edges: they all leave U_f, as if RDN_SAMPLE had kept no position for them.
         (decision.planner != nullptr && !unexplored_.LeaveOutAll().empty())))
      continue;
    Finish(Outcome::kNok,
           std::string(planner::ToString(selected.status)) + ": " + selected.reason);
    return false;
  }
}

Outcome ExplorationRun::Step() {
  if (outcome_ != Outcome::kRunning) return outcome_;
  StepRecord record;
  record.step = steps_.size();
  // 1-2. P_n <- TAKE_PERCEPTION(R, W); M.add(P_n) (and the glimpses of the last decision).
  const Sensed sensed = Sense(false);
  for (const messages::VisibilityRegion& r : pending_regions_) map_.Add(r);
  pending_regions_.clear();
  if (map_.Add(sensed.region) > 0) belief_->OnLandmarkRecognised();
  belief_->SetMapModel(map_.union_map().FullEdges());  // paper 3.3: match against the map
  Decision decision;
  planner::SelectResult selected;
  // Distance and sensing count of the map whose coverage Decide measures (before this
  // decision's glimpses, whose regions join the map at the next step).
  record.distance_m = distance_m_;
  record.sensing_operations = sensing_.size();
  const bool move = Decide(record, decision, selected);
  record.gamma = belief_->gamma();
  steps_.push_back(record);
  if (!move) return outcome_;
  // 4c. R.move(x, y, theta) along the admissible path.
  unexplored_.CountAttempt(selected.sampled_edge_id);
  MoveTo(decision, selected);
  if (options_.stop_flag != nullptr && options_.stop_flag->load()) {
    Finish(Outcome::kNok, "interrupted");
  } else if (steps_.size() >= options_.max_steps) {
    Finish(Outcome::kNok, "max_steps reached (" + std::to_string(options_.max_steps) + ")");
  }
  return outcome_;
}

bool ExplorationRun::TurnAroundWhenStuck(const Decision& decision) {
  // has_anchor (FindAnchor) is true as well when the robot stands inside C_r-.
  const geometry::Pose2 here = belief_->estimate();
  if (options_.strict_novalid || decision.has_anchor) return false;
  for (const geometry::Vec2& p : turned_around_at_)
    if ((p - here.Translation()).norm() <= options_.attempt_radius_m) return false;
  turned_around_at_.push_back(here.Translation());
  Turn(geometry::NormalizeAngle(here.theta + std::numbers::pi));
  const Sensed sensed = Sense(false);
  if (map_.Add(sensed.region) > 0) belief_->OnLandmarkRecognised();
  belief_->SetMapModel(map_.union_map().FullEdges());
  return true;
}

bool ExplorationRun::DropUnobservable() {
  Rng rng = MakeRng(options_.seed, kReportStream + 1 + steps_.size());
  bool dropped = false;
  for (const FreeEdgeReport& r : ClassifyFreeEdges(map_.union_map(), unexplored_.edges(),
                                                   map_.landmarks(), {belief_->estimate()},
                                                   options_, rng)) {
    if (r.verdict != EdgeVerdict::kNoValidCandidate && r.verdict != EdgeVerdict::kUnreachable)
      continue;
    unexplored_.MarkUnobservable(r.midpoint);
    dropped = true;
  }
  return dropped;
}

Outcome ExplorationRun::Run(const std::function<void(const StepRecord&)>& progress) {
  while (outcome_ == Outcome::kRunning) {
    Step();
    if (progress && !steps_.empty()) progress(steps_.back());
  }
  return outcome_;
}

void ExplorationRun::Finish(Outcome outcome, std::string reason) {
  outcome_ = outcome;
  reason_ = std::move(reason);
  for (const messages::VisibilityRegion& r : pending_regions_) map_.Add(r);
  pending_regions_.clear();
  Rng rng = MakeRng(options_.seed, kReportStream);
  free_edge_report_ =
      ReportFreeEdges(map_.union_map(), map_.landmarks(), {belief_->estimate()}, options_, rng);
  for (FreeEdgeReport& r : free_edge_report_) {
    if (r.verdict == EdgeVerdict::kNotReached && unexplored_.GivenUp({r.midpoint, r.length_m}))
      r.verdict = EdgeVerdict::kGivenUp;
  }
}

void Validate(const ExplorationOptions& o) {
  if (!(o.robot_radius_m > 0.0 && std::isfinite(o.robot_radius_m)))
    throw std::invalid_argument("exploration: robot_radius_m must be > 0");
  if (!(o.margin_m >= 0.0 && std::isfinite(o.margin_m)))
    throw std::invalid_argument("exploration: margin_m must be >= 0");
  if (!std::isfinite(o.narrow_margin_m))
    throw std::invalid_argument("exploration: narrow_margin_m must be finite");
  if (o.max_steps == 0) throw std::invalid_argument("exploration: max_steps must be >= 1");
  if (!(o.edge_change_m >= 0.0 && std::isfinite(o.edge_change_m)))
    throw std::invalid_argument("exploration: edge_change_m must be >= 0");
  if (!(o.odometry_noise_scale >= 0.0 && std::isfinite(o.odometry_noise_scale)))
    throw std::invalid_argument("exploration: odometry_noise_scale must be >= 0");
  if (!(o.speed_m_per_s > 0.0 && std::isfinite(o.speed_m_per_s)))
    throw std::invalid_argument("exploration: speed_m_per_s must be > 0");
  if (!(o.max_motion_step_m > 0.0 && std::isfinite(o.max_motion_step_m)))
    throw std::invalid_argument("exploration: max_motion_step_m must be > 0");
}

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kRunning: return "RUNNING";
    case Outcome::kOk: return "OK";
    case Outcome::kNok: return "NOK";
  }
  return "unknown";
}

const char* ToString(EdgeVerdict verdict) {
  switch (verdict) {
    case EdgeVerdict::kTooSmall: return "too_small";
    case EdgeVerdict::kNoValidCandidate: return "no_valid_candidate";
    case EdgeVerdict::kUnreachable: return "unreachable";
    case EdgeVerdict::kNotReached: return "not_reached";
    case EdgeVerdict::kGivenUp: return "given_up_after_visits";
  }
  return "unknown";
}

}  // namespace fleetmap::exploration
