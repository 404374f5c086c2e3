// The planner journal (central_planner/node/planner_journal.hpp) and the service's replay
// (PlannerService::Replay): records of every kind survive the file, a torn or corrupt tail is
// reported and cut, and a journal cut at any decision of a real fleet run rebuilds the identical
// map, free edges, roadmap and move in progress.
#include "central_planner/node/planner_journal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "central_planner/node/planner_snapshot.hpp"
#include "central_planner/service/planner_service.hpp"
#include "robot_agent/service/agent_service.hpp"
#include "robot_agent/service/sim_backend.hpp"
#include "shared/common/errors.hpp"
#include "shared/message_json/message_json.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"

namespace fleetmap::planner {
namespace {

namespace fs = std::filesystem;
using message_json::ToJson;

fs::path TempJournal(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "fleetmap_journal_test";
  fs::create_directories(dir);
  const fs::path path = dir / (name + "_" + std::to_string(::getpid()) + ".journal");
  fs::remove(path);
  return path;
}

std::string system_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<JournalEvent> OneOfEachKind() {
  std::vector<JournalEvent> out(6);
  out[0].kind = JournalKind::kRegion;
  out[0].source = 0xfeedbeef;
  out[0].region.robot_id = 2;
  out[0].region.sequence = 7;
  out[0].region.pose.pose = {1.25, -3.5, 0.3};
  out[0].region.region.outer.vertices = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  out[0].region.region.outer.kinds = {geometry::EdgeKind::kFull, geometry::EdgeKind::kFree,
                                      geometry::EdgeKind::kFull, geometry::EdgeKind::kFull};
  out[1].kind = JournalKind::kState;
  out[1].state.robot_id = 2;
  out[1].state.goal_id = 4;
  out[1].state.mode = messages::RobotMode::kArrived;
  out[1].state.odometry_distance_m = 12.5;
  out[2].kind = JournalKind::kAssignment;
  out[2].assignment.robot_id = 3;
  out[2].assignment.goal_id = 5;
  out[2].assignment.goal = {2.0, 1.0, -1.0};
  out[2].assignment.path = {{0.5, 0.5}, {2.0, 1.0}};
  out[2].assignment.free_edge_id = 11;
  out[2].own_region = true;
  out[2].decision_ms = 3.25;
  out[2].free_edges = 9;
  out[2].has_attempt = true;
  out[2].midpoint = {2.5, 1.5};
  out[2].attempt_length_m = 4.25;
  out[3].kind = JournalKind::kRobotLost;
  out[3].robot_id = 3;
  out[4].kind = JournalKind::kUnobservable;
  out[4].midpoint = {-1.0, 8.0};
  out[5].kind = JournalKind::kFinished;
  out[5].outcome = exploration::Outcome::kNok;
  out[5].reason = "no_valid_candidate: 12 draws";
  return out;
}

TEST(PlannerJournal, EveryKindOfRecordSurvivesTheFile) {
  const fs::path path = TempJournal("kinds");
  const std::vector<JournalEvent> events = OneOfEachKind();
  {
    JournalWriter writer(path.string(), 0);
    writer.Append(events);
    EXPECT_EQ(writer.records(), events.size());
  }
  const JournalContents read = ReadJournal(path.string());
  EXPECT_TRUE(read.problem.empty()) << read.problem;
  EXPECT_EQ(read.valid_bytes, fs::file_size(path));
  ASSERT_EQ(read.events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(read.events[i].kind, events[i].kind);
  EXPECT_EQ(read.events[0].source, 0xfeedbeefu);
  EXPECT_EQ(ToJson(read.events[0].region), ToJson(events[0].region));
  EXPECT_EQ(ToJson(read.events[1].state), ToJson(events[1].state));
  EXPECT_EQ(ToJson(read.events[2].assignment), ToJson(events[2].assignment));
  EXPECT_TRUE(read.events[2].own_region);
  EXPECT_EQ(read.events[2].decision_ms, 3.25);
  EXPECT_EQ(read.events[2].free_edges, 9u);
  EXPECT_TRUE(read.events[2].has_attempt);
  EXPECT_EQ(read.events[2].midpoint, events[2].midpoint);
  EXPECT_DOUBLE_EQ(read.events[2].attempt_length_m, 4.25);
  EXPECT_EQ(read.events[3].robot_id, 3u);
  EXPECT_EQ(read.events[4].midpoint, events[4].midpoint);
  EXPECT_EQ(read.events[5].outcome, exploration::Outcome::kNok);
  EXPECT_EQ(read.events[5].reason, events[5].reason);
}

TEST(PlannerJournal, AMissingOrEmptyFileHoldsNothing) {
  const fs::path path = TempJournal("missing");
  EXPECT_TRUE(ReadJournal(path.string()).events.empty());
  std::ofstream(path).close();
  const JournalContents empty = ReadJournal(path.string());
  EXPECT_TRUE(empty.events.empty());
  EXPECT_TRUE(empty.problem.empty());
}

// A record cut short at every possible byte (the process died inside write): the records
// before it are kept, the cut is reported, and the writer truncates the file there so that new
// records follow the good ones.
TEST(PlannerJournal, ATornTailAtAnyByteIsReportedAndCut) {
  const fs::path path = TempJournal("torn");
  const std::vector<JournalEvent> events = OneOfEachKind();
  { JournalWriter(path.string(), 0).Append({events[0], events[1]}); }
  const auto good = fs::file_size(path);
  const std::vector<std::uint8_t> last = EncodeRecord(events[2]);
  for (std::size_t cut = 1; cut < last.size(); ++cut) {
    fs::resize_file(path, good);
    {
      std::ofstream out(path, std::ios::binary | std::ios::app);
      out.write(reinterpret_cast<const char*>(last.data()), static_cast<std::streamsize>(cut));
    }
    const JournalContents read = ReadJournal(path.string());
    ASSERT_EQ(read.events.size(), 2u) << "cut at " << cut;
    EXPECT_FALSE(read.problem.empty()) << "cut at " << cut;
    EXPECT_EQ(read.valid_bytes, good);
  }
  const JournalContents torn = ReadJournal(path.string());
  { JournalWriter(path.string(), torn.valid_bytes).Append({events[3]}); }
  const JournalContents healed = ReadJournal(path.string());
  EXPECT_TRUE(healed.problem.empty()) << healed.problem;
  ASSERT_EQ(healed.events.size(), 3u);
  EXPECT_EQ(healed.events[2].kind, JournalKind::kRobotLost);
}

TEST(PlannerJournal, AFlippedByteEndsTheReadablePartAtItsRecord) {
  const fs::path path = TempJournal("flipped");
  const std::vector<JournalEvent> events = OneOfEachKind();
  { JournalWriter(path.string(), 0).Append(events); }
  const std::size_t first = 16 + EncodeRecord(events[0]).size();  // after the header
  const std::size_t target = first + 9 + 3;  // inside the second record's payload
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekg(static_cast<std::streamoff>(target));
  char byte = 0;
  f.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x40);
  f.seekp(static_cast<std::streamoff>(target));
  f.write(&byte, 1);
  f.close();
  const JournalContents read = ReadJournal(path.string());
  EXPECT_EQ(read.events.size(), 1u);
  EXPECT_NE(read.problem.find("checksum"), std::string::npos) << read.problem;
  EXPECT_EQ(read.valid_bytes, first);
}

TEST(PlannerJournal, AFileThatIsNotAJournalIsRefusedAndLeftAlone) {
  const fs::path path = TempJournal("foreign");
  { std::ofstream(path) << "robot_id,x,y\n1,2,3\n"; }
  const auto size = fs::file_size(path);
  try {
    ReadJournal(path.string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(fs::file_size(path), size);
}

// Whatever a map's observer compares: the labelled union, free edges, roadmap and landmarks,
// U_f and the move in progress.
struct Observed {
  nlohmann::json map;
  nlohmann::json free_edges = nlohmann::json::array();
  nlohmann::json unexplored = nlohmann::json::array();
  std::optional<messages::GoalAssignment> move;
  std::size_t regions = 0;
  std::size_t decisions = 0;
};

nlohmann::json EdgesJson(const std::vector<map::FreeEdge>& edges) {
  nlohmann::json out = nlohmann::json::array();
  for (const map::FreeEdge& e : edges) {
    nlohmann::json chain = nlohmann::json::array();
    for (const geometry::Vec2& p : e.chain) chain.push_back({p.x(), p.y()});
    out.push_back({{"chain", chain}, {"length", e.length_m}, {"robot", e.robot_id}});
  }
  return out;
}

Observed Take(const PlannerService& s) {
  Observed out;
  out.map = ToJson(s.MapMessage(0.0));
  out.map.erase("version");
  out.free_edges = EdgesJson(s.map().union_map().FreeEdges());
  out.unexplored = EdgesJson(s.unexplored());
  out.move = s.CurrentAssignment();
  out.regions = s.regions_integrated();
  out.decisions = s.decisions().size();
  return out;
}

void ExpectSame(const Observed& live, const Observed& replayed, std::size_t at) {
  EXPECT_EQ(live.regions, replayed.regions) << "decision " << at;
  EXPECT_EQ(live.decisions, replayed.decisions) << "decision " << at;
  EXPECT_TRUE(live.map == replayed.map) << "the map differs at decision " << at << ": "
                                        << nlohmann::json::diff(live.map, replayed.map).dump();
  EXPECT_TRUE(live.free_edges == replayed.free_edges) << "free edges differ at decision " << at;
  EXPECT_TRUE(live.unexplored == replayed.unexplored) << "U_f differs at decision " << at;
  ASSERT_EQ(live.move.has_value(), replayed.move.has_value()) << "decision " << at;
  if (live.move) {
    EXPECT_EQ(ToJson(*live.move), ToJson(*replayed.move)) << "decision " << at;
  }
}

// Robots of the simulated backend on two_rooms, each having sent its first region (from the
// source 1000 + id) and state to a planner service: the in-process fleet the replay tests run.
struct TwoRoomsFleet {
  TwoRoomsFleet(std::size_t robots, std::uint64_t seed, std::size_t expected_robots,
                double odometry_noise)
      : world(
            world::LoadWorld(std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml")) {
    options.exploration.strategy = Strategy::kPaperPredicted;
    options.exploration.seed = seed;
    options.exploration.selection.select.sensor.max_range_m = sensors.laser.range_max;
    options.exploration.selection.select.sensor.fov_rad = sensors.laser.field_of_view_rad;
    options.expected_robots = expected_robots;
    planner = std::make_unique<PlannerService>(options);
    const auto starts = world::PickStartPoses(world, robots, 0.25, seed);
    EXPECT_EQ(starts.size(), robots);
    for (std::uint32_t id = 1; id <= starts.size(); ++id) {
      agent::AgentServiceOptions a;
      a.robot_id = id;
      agents[id] = std::make_unique<agent::AgentService>(
          std::make_unique<agent::SimBackend>(world, sensors, starts[id - 1], seed * 100 + id,
                                              odometry_noise),
          sensors, a, starts[id - 1]);
      planner->OnRegion(agents[id]->Perceive(), Source(id));
      planner->OnState(agents[id]->State());
    }
  }
  static std::uint64_t Source(std::uint32_t id) { return 1000 + id; }
  // Drives `goal` to its end and feeds the arrival, the new region and every robot's state to
  // `services`; then every agent takes the first service's map.
  void CarryOut(const messages::GoalAssignment& goal,
                const std::vector<PlannerService*>& services) {
    agent::AgentService& robot = *agents.at(goal.robot_id);
    EXPECT_TRUE(robot.Start(goal));
    while (robot.moving()) robot.Step();
    const messages::VisibilityRegion region = robot.Perceive();
    const messages::RobotState state = robot.State();
    for (PlannerService* s : services) {
      s->OnState(state);
      s->OnRegion(region, Source(goal.robot_id));
      for (auto& [id, a] : agents) s->OnState(a->State());
    }
    const messages::MapUpdate map = services.front()->MapMessage(0.0);
    for (auto& [id, a] : agents) a->TakeMap(map);
  }

  world::World world;
  config::SensorConfig sensors;
  PlannerServiceOptions options;
  std::unique_ptr<PlannerService> planner;
  std::map<std::uint32_t, std::unique_ptr<agent::AgentService>> agents;
};

// Three robots explore two rooms; after every decision the journal written so far (through
// the file) is replayed into a fresh service, which must hold exactly what the live one holds.
TEST(PlannerJournalReplay, AJournalCutAtAnyDecisionRebuildsTheIdenticalMap) {
  TwoRoomsFleet fleet(3, 4, 3, 1.0);
  PlannerService& planner = *fleet.planner;
  const PlannerServiceOptions& options = fleet.options;
  const fs::path path = TempJournal("replay");
  JournalWriter writer(path.string(), 0);
  std::size_t checked = 0;
  for (std::size_t decision = 0; decision < 60; ++decision) {
    const auto goal = planner.Decide();
    writer.Append(planner.TakeJournalEvents());
    if (!goal) break;
    // Cut here (the assignment journaled, not yet carried out) and replay.
    PlannerService replayed(options);
    for (const JournalEvent& e : ReadJournal(path.string()).events) replayed.Replay(e);
    replayed.EndReplay();
    ExpectSame(Take(planner), Take(replayed), decision);
    ++checked;
    if (decision == 2) planner.OnRobotLost(goal->robot_id == 1 ? 2 : 1);  // a lost robot too
    fleet.CarryOut(*goal, {&planner});
  }
  EXPECT_EQ(planner.outcome(), exploration::Outcome::kOk) << planner.reason();
  EXPECT_GE(checked, 5u);
  PlannerService replayed(options);
  for (const JournalEvent& e : ReadJournal(path.string()).events) replayed.Replay(e);
  replayed.EndReplay();
  ExpectSame(Take(planner), Take(replayed), checked);
  EXPECT_EQ(replayed.robots_lost(), planner.robots_lost());
  EXPECT_EQ(replayed.robots_returned(), planner.robots_returned());
  // The outcome is journaled: a planner restarted after the end does not explore again.
  EXPECT_EQ(replayed.outcome(), exploration::Outcome::kOk);
  EXPECT_EQ(replayed.reason(), planner.reason());
  EXPECT_EQ(replayed.free_edge_report().size(), planner.free_edge_report().size());
}

// An interruption (Ctrl-C, a timeout) is not the exploration's outcome: a planner restarted on
// the journal goes on.
TEST(PlannerJournalReplay, AnAbortIsNotJournaled) {
  PlannerServiceOptions options;
  options.exploration.strategy = Strategy::kPaperPredicted;
  PlannerService planner(options);
  planner.Abort("interrupted");
  EXPECT_EQ(planner.outcome(), exploration::Outcome::kNok);
  EXPECT_TRUE(planner.TakeJournalEvents().empty());
}

// The snapshot (compaction): at every decision the live state goes through the snapshot file
// into a fresh service, which must hold exactly what the live one holds, and go on exactly as
// the live one does when both integrate the next regions.
TEST(PlannerSnapshot, ASnapshotAtAnyDecisionRestoresTheIdenticalServiceThatGoesOnIdentically) {
  TwoRoomsFleet fleet(2, 5, 2, 1.0);  // a seed whose run takes at least five decisions
  PlannerService& planner = *fleet.planner;
  const PlannerServiceOptions& options = fleet.options;
  const fs::path path = TempJournal("snapshot");
  std::unique_ptr<PlannerService> restored;
  std::size_t checked = 0;
  for (std::size_t decision = 0; decision < 60; ++decision) {
    if (restored) ExpectSame(Take(planner), Take(*restored), decision);  // went on identically
    const auto goal = planner.Decide();
    if (!goal) break;
    WriteSnapshot(path.string(), {decision, planner.State()});
    const std::optional<Snapshot> read = ReadSnapshot(path.string());
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->generation, decision);
    restored = std::make_unique<PlannerService>(options);
    restored->Restore(read->state);
    ExpectSame(Take(planner), Take(*restored), decision);
    EXPECT_TRUE(restored->Integrated(goal->robot_id, TwoRoomsFleet::Source(goal->robot_id),
                                     planner.robots().at(goal->robot_id).last_sequence));
    ++checked;
    fleet.CarryOut(*goal, {&planner, restored.get()});
  }
  EXPECT_EQ(planner.outcome(), exploration::Outcome::kOk) << planner.reason();
  EXPECT_GE(checked, 5u);
}

TEST(PlannerSnapshot, ACorruptSnapshotIsRefusedNamingTheFile) {
  const fs::path path = TempJournal("corrupt_snapshot");
  PlannerServiceOptions options;
  options.exploration.strategy = Strategy::kPaperPredicted;
  WriteSnapshot(path.string(), {3, PlannerService(options).State()});
  std::string text = system_text(path);
  text.replace(text.find("\"next_goal_id\""), 14, "\"next_goal_xx\"");
  { std::ofstream(path) << text; }
  try {
    ReadSnapshot(path.string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("next_goal_id"), std::string::npos) << e.what();
  }
  { std::ofstream(path) << "{\"format\": \"something else\", \"version\": 1}"; }
  EXPECT_THROW(ReadSnapshot(path.string()), InputError);
  EXPECT_FALSE(ReadSnapshot((path.string() + ".missing")).has_value());
}

// After the replay no decision is made until every robot spoke again or was lost.
TEST(PlannerJournalReplay, DecisionsWaitUntilEveryRobotIsHeardAgain) {
  TwoRoomsFleet fleet(2, 3, 1, 0.0);  // expecting one robot: the start rule is not tested here
  PlannerService& planner = *fleet.planner;
  const PlannerServiceOptions& options = fleet.options;
  auto& agents = fleet.agents;
  PlannerService replayed(options);
  for (const JournalEvent& e : planner.TakeJournalEvents()) replayed.Replay(e);
  replayed.EndReplay();
  EXPECT_FALSE(replayed.Decide().has_value()) << "no robot heard since the restart";
  replayed.OnState(agents[1]->State());
  EXPECT_FALSE(replayed.Decide().has_value()) << "robot 2 not heard yet";
  replayed.OnRobotLost(2);
  const auto goal = replayed.Decide();
  ASSERT_TRUE(goal.has_value()) << replayed.reason();
  EXPECT_EQ(goal->robot_id, 1u);
}

}  // namespace
}  // namespace fleetmap::planner
