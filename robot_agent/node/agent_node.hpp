#pragma once
// The robot agent's DDS adapter (issue 4, section 2; ARCHITECTURE.md "nodes"): publishes the
// agent's visibility regions and states, takes its goal assignments and the planner's map (the
// agent's scan-matching model, paper 3.3), follows each goal piece by piece, paced in time (a
// piece of d seconds of robot time sleeps d / time_scale of wall time, so simulations run
// faster than real time), then perceives at the goal and reports arrival; a robot that drives
// itself (a replayed log) instead perceives every sensing spacing along its own motion.
// Regions the planner's status does not acknowledge are re-published. It stops on GOAL_STOP,
// when the planner reports a finished run, or on the stop flag. Single-threaded: samples are taken in the loop, never handled in DDS callbacks.
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <utility>
#include <string>

#include "robot_agent/service/agent_service.hpp"
#include "robot_agent/service/region_outbox.hpp"
#include "shared/dds/participant.hpp"

namespace fleetmap::agent {

struct AgentNodeOptions {
  dds::ParticipantOptions participant;
  double time_scale = 1.0;  // robot seconds per wall-clock second (> 0)
  std::chrono::milliseconds state_period{250};  // state heartbeat while idle or moving
  // No assignment and no planner status for this long ends the agent (the planner is gone).
  std::chrono::seconds idle_timeout{600};
  // Regions the planner's status has not acknowledged are re-published (region_outbox.hpp).
  RegionOutboxOptions outbox;
  // A robot that drives itself (replay) perceives and publishes a region whenever its estimate
  // has moved this far or turned this much since the last one.
  double sensing_spacing_m = 1.0;
  double sensing_spacing_rad = 1.5;
  // After each of its regions such a robot waits this long at most for the planner's map that
  // includes it, so a replay faster than real time matches against the same map whatever the
  // machine's load (a robot at real speed has it long before its next region).
  std::chrono::milliseconds map_wait{5000};
  const std::atomic<bool>* stop = nullptr;
};

// How often the agent rebuilt its link to the planner (AgentNode::ResendUnacknowledged).
struct LinkRecoveries {
  std::size_t region_writers = 0;  // region writers recreated
  std::size_t participants = 0;    // DDS participants recreated (every endpoint anew)
  // Of those, the ones because the network interfaces changed while the planner was silent
  // (not counted against kMaxNewParticipants: each follows an observed change).
  std::size_t interface_changes = 0;
};

// Why the agent's loop ended.
enum class AgentExit : std::uint8_t { kStopped, kPlannerFinished, kInterrupted, kIdleTimeout };
const char* ToString(AgentExit exit);

class AgentNode {
 public:
  AgentNode(AgentService& service, AgentNodeOptions options);
  ~AgentNode();
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  AgentExit Run();
  const RegionOutbox& outbox() const { return outbox_; }
  const LinkRecoveries& link_recoveries() const { return recoveries_; }

 private:
  struct Endpoints;
  void PerceiveAndPublish();
  void PublishState();
  // Publishes the state when the state period has passed since the last one.
  void Heartbeat();
  // Takes the newest map update as the scan-matching model (AgentService::TakeMap).
  void TakeMap();
  // Takes pending maps, assignments and statuses; true when the loop must end (sets exit_),
  // and from then on.
  bool TakeCommands();
  bool TakeCommandsOnce();
  // Starts the pending goal once a planner status names it as the move in progress.
  void StartPendingGoal();
  void FollowGoal();
  // Run for a robot that drives itself: perceive every sensing spacing until its motion ends.
  AgentExit RunSelfDriven();
  bool MovedSinceSensing() const;
  // True once the planner's status acknowledged region `sequence` and the map taken since is
  // at least the one of that status.
  bool MapIncludes(std::uint64_t sequence) const;
  // Waits (map_wait at most) until MapIncludes(sequence), taking commands meanwhile.
  void AwaitMapWith(std::uint64_t sequence);
  // Waits for the planner's first status; false when the loop must end first.
  bool AwaitPlanner();
  // Re-publishes the regions the planner has not acknowledged, while it is heard from; when
  // rounds of that bring no acknowledgement, rebuilds the link (RebuildLink).
  void ResendUnacknowledged();
  // Writes these regions again on the region writer (logged one by one).
  void Republish(const std::vector<messages::VisibilityRegion>& regions);
  // The regions to send in this unacknowledged round: the due ones, or all pending ones in
  // order after a new region writer or a new participant.
  std::vector<messages::VisibilityRegion> RebuildLink(std::vector<messages::VisibilityRegion> due);
  // Deletes the participant and every endpoint, creates them anew; returns every pending
  // region (rearmed) to send again in order. `why` goes into the log.
  // `counted`: the recreation counts against kMaxNewParticipants.
  std::vector<messages::VisibilityRegion> RecreateParticipant(const std::string& why,
                                                              bool counted = true);
  // A new participant when the planner, heard before, has been silent for
  // kPlannerSilenceBeforeNewParticipant (since the last new participant, too), or silent for
  // kSilenceBeforeInterfaceCheck while the network interfaces differ from the participant's.
  void RecoverFromPlannerSilence();
  // The interfaces' fingerprint (dds/network_interfaces.hpp) when it differs from the one the
  // participant was created with; read at most every kInterfaceCheckPeriod.
  std::optional<std::string> ChangedInterfaces();
  void SleepRobotTime(double robot_seconds);
  bool Stopped() const;
  double Seconds() const;  // since the node started (the outbox's clock)
  AgentExit Finish();

  AgentService& service_;
  AgentNodeOptions options_;
  std::unique_ptr<Endpoints> endpoints_;
  AgentExit exit_ = AgentExit::kStopped;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_contact_;
  std::chrono::steady_clock::time_point last_state_;
  std::chrono::steady_clock::time_point last_status_;
  RegionOutbox outbox_;
  // Rounds of re-publication without an acknowledgement. After kRoundsBeforeNewWriter the
  // region writer is recreated; after kRoundsBeforeNewParticipant more the whole participant
  // (at most kMaxNewParticipants times per run, counting those after a planner silence); an
  // acknowledgement starts the count anew.
  // Each step gives the pending regions their max_resends back (RegionOutbox::Rearm).
  static constexpr std::size_t kRoundsBeforeNewWriter = 2;
  static constexpr std::size_t kRoundsBeforeNewParticipant = 1;
  static constexpr std::size_t kMaxNewParticipants = 3;
  static constexpr std::chrono::seconds kPlannerSilenceBeforeNewParticipant{10};
  // The participant's lease (config/dds/fastdds_profiles.xml): silent this long, the planner
  // has dropped this participant, and a participant that misses an interface is replaced.
  static constexpr std::chrono::seconds kSilenceBeforeInterfaceCheck{2};
  static constexpr std::chrono::milliseconds kInterfaceCheckPeriod{250};
  std::chrono::steady_clock::time_point participant_recreated_at_{};
  std::string participant_interfaces_;  // the fingerprint when the participant was created
  std::size_t counted_recreations_ = 0;  // against kMaxNewParticipants
  std::chrono::steady_clock::time_point interfaces_checked_at_{};
  std::size_t unacknowledged_rounds_ = 0;
  bool writer_recreated_ = false;  // since the last acknowledgement
  std::optional<std::uint64_t> ladder_ack_;  // acknowledged_ sequence the count started from
  LinkRecoveries recoveries_;
  geometry::Pose2 last_sensing_;
  bool goal_refusal_logged_ = false;
  bool ending_ = false;
  std::optional<messages::GoalAssignment> pending_goal_;
  // moving_robot and moving_goal_id of the latest planner status.
  std::pair<std::uint32_t, std::uint64_t> planner_moving_{0, 0};
  std::uint64_t last_published_ = 0;  // sequence of the last region published
  // The last region sequence the planner acknowledged and its region count at that status.
  std::optional<std::pair<std::uint64_t, std::uint32_t>> acknowledged_;
};

}  // namespace fleetmap::agent
