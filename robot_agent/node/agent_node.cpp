#include "robot_agent/node/agent_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <thread>

#include "shared/dds/endpoints.hpp"
#include "shared/dds/network_interfaces.hpp"

namespace fleetmap::agent {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

const char* ToString(AgentExit exit) {
  switch (exit) {
    case AgentExit::kStopped: return "stopped by the planner";
    case AgentExit::kPlannerFinished: return "the planner finished";
    case AgentExit::kInterrupted: return "interrupted";
    case AgentExit::kIdleTimeout: return "no planner contact (idle timeout)";
  }
  return "unknown";
}

// In secure mode the robot's region and state live in its own partition "robot_<id>", the only
// one its permissions let it publish in (docs/security.md); otherwise the default partition.
namespace {
std::string OwnPartition(const dds::ParticipantOptions& options, std::uint32_t robot_id) {
  return options.security.Enabled() ? dds::RobotPartition(robot_id) : std::string();
}
}  // namespace

struct AgentNode::Endpoints {
  Endpoints(const dds::ParticipantOptions& options, std::uint32_t robot_id)
      : participant(options),
        partition(OwnPartition(options, robot_id)),
        regions(std::make_unique<dds::Writer<messages::VisibilityRegion>>(
            participant, dds::kRegionTopic, partition)),
        states(participant, dds::kStateTopic, partition),
        assignments(participant, dds::kAssignmentTopic),
        status(participant, dds::kStatusTopic),
        map(participant, dds::kMapTopic) {}
  // A new region writer (a new GUID, discovered anew); the old one is deleted first.
  void RecreateRegionWriter() {
    regions.reset();
    regions = std::make_unique<dds::Writer<messages::VisibilityRegion>>(
        participant, dds::kRegionTopic, partition);
  }
  dds::Participant participant;
  std::string partition;
  std::unique_ptr<dds::Writer<messages::VisibilityRegion>> regions;
  dds::Writer<messages::RobotState> states;
  dds::Reader<messages::GoalAssignment> assignments;
  dds::Reader<messages::PlannerStatus> status;
  dds::Reader<messages::MapUpdate> map;
};

AgentNode::AgentNode(AgentService& service, AgentNodeOptions options)
    : service_(service),
      options_(std::move(options)),
      endpoints_(std::make_unique<Endpoints>(options_.participant, service.robot_id())),
      started_(Clock::now()),
      last_contact_(Clock::now()),
      last_state_(Clock::now()),
      last_status_(Clock::time_point::min()),
      outbox_(options_.outbox),
      participant_interfaces_(dds::NetworkInterfaceFingerprint()) {
  if (!(options_.time_scale > 0.0)) throw std::invalid_argument("agent: time_scale must be > 0");
}

AgentNode::~AgentNode() = default;

bool AgentNode::Stopped() const { return options_.stop != nullptr && options_.stop->load(); }

double AgentNode::Seconds() const {
  return std::chrono::duration<double>(Clock::now() - started_).count();
}

void AgentNode::PerceiveAndPublish() {
  const messages::VisibilityRegion region = service_.Perceive();
  endpoints_->regions->Write(region);
  outbox_.Published(region, Seconds());
  last_published_ = region.sequence;
  last_sensing_ = service_.estimate();
  spdlog::debug("robot_agent {}: region {} ({} vertices)", service_.robot_id(), region.sequence,
                region.region.outer.vertices.size());
}

void AgentNode::PublishState() {
  endpoints_->states.Write(service_.State());
  last_state_ = Clock::now();
}

void AgentNode::TakeMap() {
  std::optional<messages::MapUpdate> newest;
  while (auto map = endpoints_->map.Take()) {
    if (!map->Ok()) continue;
    last_contact_ = Clock::now();
    newest = std::move(map->value);
  }
  if (newest && service_.TakeMap(*newest))
    spdlog::debug("robot_agent {}: map version {} ({} polygons) is the matching model",
                  service_.robot_id(), newest->version, newest->polygons.size());
}

void AgentNode::StartPendingGoal() {
  // A goal is followed once a planner status names it as the move in progress; a goal the
  // planner has moved past (a later goal in progress, e.g. one left in the assignment topic's
  // history from before a previous process of this robot was lost) is dropped.
  if (!pending_goal_) return;
  const messages::GoalAssignment goal = *pending_goal_;
  const auto [robot, goal_id] = planner_moving_;
  if (robot == service_.robot_id() && goal_id == goal.goal_id) {
    pending_goal_.reset();
    if (service_.Start(goal)) {
      spdlog::info("robot_agent {}: goal {} ({} waypoints)", service_.robot_id(), goal.goal_id,
                   goal.path.size());
    } else if (service_.backend().DrivesItself() && !goal_refusal_logged_) {
      goal_refusal_logged_ = true;
      spdlog::warn("robot_agent {}: goal {} ignored: the {} backend drives itself (run the "
                   "planner with --map-only)",
                   service_.robot_id(), goal.goal_id, service_.backend().Name());
    }
  } else if (goal_id > goal.goal_id) {
    spdlog::info("robot_agent {}: goal {} dropped: the planner is at goal {} (robot {})",
                 service_.robot_id(), goal.goal_id, goal_id, robot);
    pending_goal_.reset();
  }
}

bool AgentNode::TakeCommands() {
  if (ending_) return true;
  ending_ = TakeCommandsOnce();
  return ending_;
}

bool AgentNode::TakeCommandsOnce() {
  TakeMap();
  while (auto status = endpoints_->status.Take()) {
    if (!status->Ok()) continue;
    last_contact_ = Clock::now();
    last_status_ = last_contact_;
    for (const messages::RobotProgress& robot : status->value.robots) {
      if (robot.robot_id != service_.robot_id()) continue;
      outbox_.Acknowledged(robot);
      if (robot.regions > 0 && (!acknowledged_ || robot.last_region_sequence > acknowledged_->first))
        acknowledged_ = {robot.last_region_sequence, status->value.regions_integrated};
    }
    planner_moving_ = {status->value.moving_robot, status->value.moving_goal_id};
    const messages::PlannerState s = status->value.state;
    if (s == messages::PlannerState::kFinishedOk || s == messages::PlannerState::kFinishedNok) {
      exit_ = AgentExit::kPlannerFinished;
      return true;
    }
  }
  while (auto in = endpoints_->assignments.Take()) {
    if (!in->Ok() || in->value.robot_id != service_.robot_id()) continue;
    last_contact_ = Clock::now();
    if (in->value.kind == messages::GoalKind::kStop) {
      exit_ = AgentExit::kStopped;
      return true;
    }
    pending_goal_ = in->value;
  }
  StartPendingGoal();
  if (Stopped()) {
    exit_ = AgentExit::kInterrupted;
    return true;
  }
  if (Clock::now() - last_contact_ > options_.idle_timeout) {
    exit_ = AgentExit::kIdleTimeout;
    return true;
  }
  return false;
}

void AgentNode::SleepRobotTime(double robot_seconds) {
  const auto wall = std::chrono::duration<double>(robot_seconds / options_.time_scale);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(wall);
  while (Clock::now() < until && !Stopped()) {
    std::this_thread::sleep_for(std::min<Clock::duration>(until - Clock::now(),
                                                          std::chrono::milliseconds(20)));
    Heartbeat();  // a slow motion piece must not look like a silent robot to the planner
  }
}

void AgentNode::FollowGoal() {
  PublishState();
  while (service_.moving() && !Stopped()) {
    TakeMap();  // the map of the last region integrated may arrive after the assignment
    SleepRobotTime(service_.Step());
    Heartbeat();
  }
  if (service_.mode() == messages::RobotMode::kArrived) {
    PerceiveAndPublish();
    spdlog::info("robot_agent {}: arrived at goal {}", service_.robot_id(), service_.goal_id());
  } else if (service_.mode() == messages::RobotMode::kFailed) {
    spdlog::warn("robot_agent {}: goal {} failed", service_.robot_id(), service_.goal_id());
  }
  PublishState();
}

void AgentNode::ResendUnacknowledged() {
  // Only while the planner is heard from: a planner that is not there acknowledges nothing,
  // and transient-local durability gives a late one the history anyway.
  if (Clock::now() - last_status_ > std::chrono::seconds(2)) return;
  const std::optional<std::uint64_t> acknowledged =
      acknowledged_ ? std::optional<std::uint64_t>(acknowledged_->first) : std::nullopt;
  if (outbox_.pending() == 0 || acknowledged != ladder_ack_) {
    unacknowledged_rounds_ = 0;
    writer_recreated_ = false;
    ladder_ack_ = acknowledged;
  }
  std::vector<messages::VisibilityRegion> due = outbox_.Due(Seconds());
  if (!due.empty()) Republish(RebuildLink(std::move(due)));
}

void AgentNode::Republish(const std::vector<messages::VisibilityRegion>& regions) {
  for (const messages::VisibilityRegion& region : regions) {
    endpoints_->regions->Write(region);
    spdlog::info("robot_agent {}: re-published region {} (not acknowledged by the planner)",
                 service_.robot_id(), region.sequence);
  }
}

std::vector<messages::VisibilityRegion> AgentNode::RebuildLink(
    std::vector<messages::VisibilityRegion> due) {
  ++unacknowledged_rounds_;
  if (!writer_recreated_ && unacknowledged_rounds_ > kRoundsBeforeNewWriter) {
    // The planner is heard but keeps missing this writer's regions: seen after a 10 s link
    // cut through a Discovery Server, when the planner's region reader never matched the old
    // writer again while every other endpoint did. A new writer is discovered anew.
    endpoints_->RecreateRegionWriter();
    writer_recreated_ = true;
    unacknowledged_rounds_ = 0;
    ++recoveries_.region_writers;
    spdlog::warn("robot_agent {}: the planner acknowledges no region of this writer; region "
                 "writer recreated",
                 service_.robot_id());
    outbox_.Rearm();
    return outbox_.All(Seconds());  // in order: the planner's acknowledgement is cumulative
  }
  if (writer_recreated_ && unacknowledged_rounds_ > kRoundsBeforeNewParticipant &&
      counted_recreations_ < kMaxNewParticipants) {
    // Seen with DDS-Security on a loaded machine: the planner's region reader matched neither
    // this participant's first region writer nor the recreated one, while the planner's status
    // reached this agent and its state reached the planner. A new participant authenticates
    // and discovers every endpoint anew; the planner releases the old writers' bindings.
    return RecreateParticipant("the planner still acknowledges no region");
  }
  return due;
}

std::vector<messages::VisibilityRegion> AgentNode::RecreateParticipant(const std::string& why,
                                                                       bool counted) {
  endpoints_.reset();
  participant_interfaces_ = dds::NetworkInterfaceFingerprint();
  endpoints_ = std::make_unique<Endpoints>(options_.participant, service_.robot_id());
  writer_recreated_ = false;
  unacknowledged_rounds_ = 0;
  participant_recreated_at_ = Clock::now();
  ++recoveries_.participants;
  if (counted) {
    ++counted_recreations_;
    spdlog::warn("robot_agent {}: {}; DDS participant recreated ({} of at most {})",
                 service_.robot_id(), why, counted_recreations_, kMaxNewParticipants);
  } else {
    ++recoveries_.interface_changes;
    spdlog::warn("robot_agent {}: {}; DDS participant recreated", service_.robot_id(), why);
  }
  outbox_.Rearm();
  return outbox_.All(Seconds());
}

std::optional<std::string> AgentNode::ChangedInterfaces() {
  const auto now = Clock::now();
  if (now - interfaces_checked_at_ < kInterfaceCheckPeriod) return std::nullopt;
  interfaces_checked_at_ = now;
  std::string now_seen = dds::NetworkInterfaceFingerprint();
  if (now_seen == participant_interfaces_) return std::nullopt;
  return now_seen;
}

void AgentNode::RecoverFromPlannerSilence() {
  const auto now = Clock::now();
  if (last_status_ == Clock::time_point::min()) return;
  // Seen in netns_fleet_test: a participant recreated while the robot's link was down (47 ms
  // before it came back) never heard the planner, since Fast DDS lists interfaces only at
  // creation. The planner silent, a participant that misses an interface is replaced at once.
  if (now - last_status_ >= kSilenceBeforeInterfaceCheck &&
      now - participant_recreated_at_ >= kSilenceBeforeInterfaceCheck) {
    if (const std::optional<std::string> seen = ChangedInterfaces()) {
      const std::string was = participant_interfaces_;
      Republish(RecreateParticipant("the network interfaces changed from [" + was + "] to [" +
                                        *seen + "] while the planner was silent",
                                    false));
      PublishState();
      return;
    }
  }
  // Seen on a clean-clone CI run: after the planner was killed and restarted from its journal,
  // one agent never matched the new planner process (neither its status nor its assignments
  // arrived, and the planner never heard the agent's state) while the other agents did. A
  // planner heard before and silent this long gets a new participant of this agent, which
  // discovers it anew; one that is really gone costs at most kMaxNewParticipants of them.
  if (counted_recreations_ >= kMaxNewParticipants) return;
  const auto since = std::max(last_status_, participant_recreated_at_);
  if (now - since < kPlannerSilenceBeforeNewParticipant) return;
  const auto silent = std::chrono::duration_cast<std::chrono::seconds>(now - last_status_);
  Republish(RecreateParticipant("the planner has been silent for " +
                                std::to_string(silent.count()) + " s"));
  PublishState();
}

bool AgentNode::MovedSinceSensing() const {
  const geometry::Pose2& now = service_.estimate();
  return (now.Translation() - last_sensing_.Translation()).norm() >= options_.sensing_spacing_m ||
         std::abs(geometry::NormalizeAngle(now.theta - last_sensing_.theta)) >=
             options_.sensing_spacing_rad;
}

bool AgentNode::MapIncludes(std::uint64_t sequence) const {
  // The status acknowledging `sequence` names the planner's region count then; the map of that
  // count (its version) holds the region.
  return acknowledged_ && acknowledged_->first >= sequence &&
         service_.map_version() >= acknowledged_->second;
}

void AgentNode::Heartbeat() {
  if (Clock::now() - last_state_ >= options_.state_period) PublishState();
}

void AgentNode::AwaitMapWith(std::uint64_t sequence) {
  const auto deadline = Clock::now() + options_.map_wait;
  while (!MapIncludes(sequence) && Clock::now() < deadline && !Stopped()) {
    endpoints_->status.Raw().wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
    if (TakeCommands()) return;
    Heartbeat();
  }
}

bool AgentNode::AwaitPlanner() {
  while (last_status_ == Clock::time_point::min()) {
    if (TakeCommands()) return false;
    endpoints_->status.Raw().wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50000000));
    Heartbeat();
  }
  return true;
}

AgentExit AgentNode::RunSelfDriven() {
  // A robot that drives itself does not wait for goals: it waits for the planner once, so
  // that its first regions are integrated and matched against, then follows its own motion.
  if (!AwaitPlanner()) return Finish();
  AwaitMapWith(last_published_);
  while (!TakeCommands()) {
    RecoverFromPlannerSilence();
    ResendUnacknowledged();
    if (service_.mode() != messages::RobotMode::kDone) {
      const double seconds = service_.FollowRobot();
      if (service_.mode() == messages::RobotMode::kDone) {
        PerceiveAndPublish();
        PublishState();
        spdlog::info("robot_agent {}: the {} backend's motion ended ({} regions)",
                     service_.robot_id(), service_.backend().Name(), service_.sensing().size());
        continue;
      }
      SleepRobotTime(seconds);
      if (MovedSinceSensing()) {
        PerceiveAndPublish();
        AwaitMapWith(last_published_);
      }
    } else {
      endpoints_->status.Raw().wait_for_unread_message(
          eprosima::fastrtps::Duration_t(0, 50000000));
    }
    Heartbeat();
  }
  return Finish();
}

AgentExit AgentNode::Run() {
  PerceiveAndPublish();
  PublishState();
  if (service_.backend().DrivesItself()) return RunSelfDriven();
  while (!TakeCommands()) {
    RecoverFromPlannerSilence();
    ResendUnacknowledged();
    if (service_.moving()) {
      FollowGoal();
      continue;
    }
    Heartbeat();
    endpoints_->assignments.Raw().wait_for_unread_message(
        eprosima::fastrtps::Duration_t(0, 50000000));
  }
  return Finish();
}

AgentExit AgentNode::Finish() {
  PublishState();
  const eprosima::fastrtps::Duration_t wait(2, 0);
  endpoints_->regions->Raw().wait_for_acknowledgments(wait);
  endpoints_->states.Raw().wait_for_acknowledgments(wait);
  return exit_;
}

}  // namespace fleetmap::agent
