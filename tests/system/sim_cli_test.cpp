// `fleetmap sim` end to end (issue 4, "what must show"): the real central_planner and three
// real robot_agent processes over Fast DDS on loopback explore a real KTH floor; bad samples
// injected by a test publisher are rejected and counted while the run still ends OK; Ctrl-C
// stops every process and keeps the map; bad flags give exit status 2 with a clear message.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <regex>
#include <string>

#include "shared/dds/endpoints.hpp"
#include "shared/dds/participant.hpp"
#include "shared/dds/topics.hpp"
#include "tests/system/system_test_files.hpp"
#include "tools/fleetmap/child_process.hpp"

namespace fleetmap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kWorld = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/50055647.world";
const std::string kScenario =
    std::string(FLEETMAP_SOURCE_DIR) + "/config/scenarios/kth_three_robots.yaml";

fs::path OutDir(const std::string& name) { return system_test::OutDir("sim", name); }
std::uint32_t RandomDomain() { return system_test::RandomTestDomain("sim_cli_test"); }
using system_test::ReadJson;
using system_test::ReadText;
using system_test::MetricsAfterExit0;
using system_test::NoProcessOfDomain;
using system_test::AgentPid;

std::vector<std::string> SimArgv(const fs::path& out, std::uint32_t domain) {
  return {FLEETMAP_BINARY, "sim", "--world", kWorld, "--robots", "3", "--out", out.string(),
          "--seed", "1", "--domain", std::to_string(domain), "--timeout", "600",
          "--no-odometry-noise"};
}

void ExpectCompleteRun(const json& m) {
  ASSERT_TRUE(m.contains("robots") && m.contains("processes")) << m.dump();
  EXPECT_EQ(m.value("outcome", ""), "OK") << m.value("reason", "");
  EXPECT_GE(m.value("coverage", 0.0), 0.98);
  EXPECT_EQ(m.value("wall_crossings", 1), 0);
  EXPECT_EQ(m.value("safe_region_violations", 1), 0);
  ASSERT_EQ(m["robots"].size(), 3u);
  std::size_t moved = 0;
  for (const json& r : m["robots"]) {
    EXPECT_GE(r.value("sensing_operations", 0), 1) << "robot " << r.value("id", 0);
    moved += r.value("distance_m", 0.0) > 0.0 ? 1 : 0;
  }
  EXPECT_GE(moved, 2u) << "the work should be shared";
  EXPECT_EQ(m["processes"]["agent_exits"], json({0, 0, 0}));
}

TEST(SimCli, ThreeAgentsAndThePlannerExploreAKthFloor) {
  const fs::path out = OutDir("three_agents");
  const std::uint32_t domain = RandomDomain();
  cli::ChildProcess sim("fleetmap sim", SimArgv(out, domain), (out / "sim.log").string());
  const json m = MetricsAfterExit0(sim, out);
  ExpectCompleteRun(m);
  EXPECT_EQ(m.value("rejects", json::object()).value("non_finite", 1), 0);
  EXPECT_NE(ReadText(out / "map.svg").find("<svg"), std::string::npos);
  EXPECT_GT(ReadJson(out / "map.json")["polygons"].size(), 0u);
  EXPECT_TRUE(NoProcessOfDomain(domain));
}

// The planner service's narrow retry (ExplorationOptions::narrow_margin_m; docs/benchmark.md,
// problem 7): one robot over DDS, exact localisation, a 0.58 m door that C_r- with the 0.05 m
// margin never passes. With the retry turned off (robot.narrow_margin_m: -1) the second room
// stays unexplored (76 % measured); with the default retry the run covers it.
TEST(SimCli, ThePlannerServiceTakesANarrowDoorOnlyWithItsNarrowRetry) {
  const std::string world = std::string(FLEETMAP_TEST_DATA_DIR) + "/worlds/narrow_door_058.yaml";
  const auto run = [&](const std::string& name, bool retry) {
    const fs::path out = OutDir("narrow_door_" + name);
    std::ofstream(out / "robot.yaml") << "robot:\n  narrow_margin_m: " << (retry ? "0.01" : "-1")
                                      << "\n";
    const std::uint32_t domain = RandomDomain();
    cli::ChildProcess sim("fleetmap sim",
                          {FLEETMAP_BINARY, "sim", "--world", world, "--robots", "1", "--out",
                           out.string(), "--config", (out / "robot.yaml").string(), "--domain",
                           std::to_string(domain), "--timeout", "120", "--no-odometry-noise",
                           "--no-matching"},
                          (out / "sim.log").string());
    const json m = MetricsAfterExit0(sim, out);
    EXPECT_EQ(m.value("safe_region_violations", 1), 0) << name;
    return m.value("coverage", 0.0);
  };
  EXPECT_LT(run("off", false), 0.9);
  EXPECT_GT(run("retry", true), 0.99);
}

// Pioneer-class odometry noise (config/sensors/default.yaml): the agents stay localised by
// matching against the planner's map. The run depends on DDS timing, so the bounds separate a
// run that ends with a usable map from one whose robots are lost (a lost robot leaves wall errors
// of a metre and more). Measured (13 Dec 2026, seed 1, nine runs): OK, coverage 99.84-99.94 %,
// wall error 1.1-4.5 cm in eight runs and 26.8 cm in one (localisation error 1.7-12.5 cm, and
// 39 cm), two true motions through a wall in one run (not asserted: issue 3's open work).
TEST(SimCli, ThreeAgentsWithOdometryNoiseStayLocalised) {
  const fs::path out = OutDir("odometry_noise");
  const std::uint32_t domain = RandomDomain();
  std::vector<std::string> argv = SimArgv(out, domain);
  argv.pop_back();  // --no-odometry-noise
  cli::ChildProcess sim("fleetmap sim", argv, (out / "sim.log").string());
  const json m = MetricsAfterExit0(sim, out);
  EXPECT_EQ(m.value("outcome", ""), "OK") << m.value("reason", "");
  EXPECT_GE(m.value("coverage", 0.0), 0.98);
  EXPECT_EQ(m.value("safe_region_violations", 1), 0);
  EXPECT_LT(m.value("wall_error_m", 1.0), 0.5);
  EXPECT_LT(m.value("localization_error_m", 1.0), 1.0);
}

TEST(SimCli, BadSamplesAreRejectedAndCountedAndTheRunStillEndsOk) {
  const fs::path out = OutDir("bad_samples");
  const std::uint32_t domain = RandomDomain();
  cli::ChildProcess sim("fleetmap sim", SimArgv(out, domain), (out / "sim.log").string());
  cli::ChildProcess injector("bad_sample_publisher",
                             {BAD_SAMPLE_PUBLISHER, "--domain", std::to_string(domain),
                              "--robot-id", "1", "--own-robot-id", "9"},
                             (out / "injector.log").string());
  const auto injected = injector.WaitFor(std::chrono::minutes(2));
  ASSERT_TRUE(injected.has_value());
  EXPECT_EQ(*injected, 0) << ReadText(out / "injector.log");
  const json m = MetricsAfterExit0(sim, out);
  ExpectCompleteRun(m);
  const json r = m.value("rejects", json::object());
  for (const char* reason : {"non_finite", "not_simple", "label_mismatch", "unknown_robot",
                             "stale_sequence", "too_large"})
    EXPECT_GE(r.value(reason, 0), 1) << reason << " not counted: " << r.dump();
}

// The robot moving now according to the sim's latest progress line, 0 when none.
std::uint32_t MovingRobot(const fs::path& log) {
  const std::string text = ReadText(log);
  const auto at = text.rfind("moving robot ");
  if (at == std::string::npos) return 0;
  return static_cast<std::uint32_t>(std::stoul(text.substr(at + 13)));
}

// The latest state of `robot_id` taken from `reader` (the previous one when none is new).
void KeepLatestState(dds::Reader<messages::RobotState>& reader, std::uint32_t robot_id,
                     std::optional<messages::RobotState>& latest) {
  while (auto s = reader.Take())
    if (s->Ok() && s->value.robot_id == robot_id) latest = s->value;
}

// Issue 5, robot loss and return: an agent killed with SIGKILL in the middle of its move. The
// planner notices the silence (2 s), cancels the move, another robot takes the work over; a new
// process of the same robot, started where the old one stopped, is bound anew and takes part
// again; the run still ends OK with the coverage of a complete run.
TEST(SimCli, AnAgentKilledMidMoveIsReplacedThenReturnsAndTheRunEndsOk) {
  const fs::path out = OutDir("killed_agent");
  const std::uint32_t domain = RandomDomain();
  dds::ParticipantOptions options;
  options.domain_id = domain;
  options.profiles_file = std::string(FLEETMAP_SOURCE_DIR) + "/" +
                          std::string(dds::kProfilesFileRelative);
  dds::Participant observer(options);
  dds::Reader<messages::RobotState> states(observer, dds::kStateTopic);
  cli::ChildProcess sim("fleetmap sim", SimArgv(out, domain), (out / "sim.log").string());
  std::uint32_t victim = 0;
  for (int i = 0; i < 600 && victim == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string log = ReadText(out / "sim.log");
    if (log.find("regions") != std::string::npos) victim = MovingRobot(out / "sim.log");
  }
  ASSERT_NE(victim, 0u) << "no robot moved: " << ReadText(out / "sim.log");
  const pid_t pid = AgentPid(domain, victim);
  ASSERT_GT(pid, 0) << "robot_agent " << victim << " not found";
  std::optional<messages::RobotState> last;
  // The observer's reader may match after the run started (a loaded machine): the victim's
  // state, seen before the kill, is where the new process starts.
  for (int i = 0; i < 100 && !last; ++i) {
    KeepLatestState(states, victim, last);
    if (!last) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  KeepLatestState(states, victim, last);
  ASSERT_TRUE(last.has_value()) << "no state of robot " << victim << " seen";

  const fs::path planner_log = out / "logs" / "central_planner.log";
  for (int i = 0; i < 100 && ReadText(planner_log).find("lost") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_NE(ReadText(planner_log).find("silent"), std::string::npos) << "the loss went unnoticed";
  const geometry::Pose2& at = last->pose.pose;
  const fs::path again = out / "restarted";
  cli::ChildProcess restarted(
      "robot_agent", {ROBOT_AGENT, "--robot-id", std::to_string(victim), "--world", kWorld,
                      "--start", std::to_string(at.x) + "," + std::to_string(at.y) + "," +
                                     std::to_string(at.theta),
                      "--domain", std::to_string(domain), "--seed", "7", "--time-scale", "20",
                      "--no-odometry-noise", "--out", again.string()},
      (out / "restarted.log").string());

  const json m = MetricsAfterExit0(sim, out);
  const auto restarted_status = restarted.WaitFor(std::chrono::seconds(60));
  // Seen once in about 30 loaded runs, never explained: the logs say whether the new process
  // ever heard the planner (its goals) and whether the planner heard it (returned).
  ASSERT_TRUE(restarted_status.has_value())
      << "the restarted agent did not end; its log:\n" << ReadText(out / "restarted.log")
      << "\nthe planner's log:\n" << ReadText(planner_log);
  EXPECT_EQ(*restarted_status, 0) << ReadText(out / "restarted.log");
  EXPECT_EQ(m.value("outcome", ""), "OK") << m.value("reason", "");
  EXPECT_GE(m.value("coverage", 0.0), 0.98);
  EXPECT_GE(m.value("robots_lost", 0), 1);
  EXPECT_GE(m.value("robots_returned", 0), 1) << "the new process's state must be accepted";
  ASSERT_TRUE(m.contains("processes")) << m.dump();
  EXPECT_EQ(m["processes"]["agent_exits"][victim - 1], 128 + SIGKILL);
  EXPECT_GE(ReadJson(again / ("agent_" + std::to_string(victim) + ".json"))
                .value("sensing_operations", 0),
            1);
  // The new process must not follow the goal its predecessor was killed on (the planner
  // disposes it): every goal it took was chosen after the loss.
  const std::string planner_text = ReadText(planner_log);
  const std::string before_loss = planner_text.substr(0, planner_text.find("silent"));
  std::uint64_t last_goal_before = 0;
  const std::regex issued(R"(goal (\d+) -> robot)");
  for (auto it = std::sregex_iterator(before_loss.begin(), before_loss.end(), issued);
       it != std::sregex_iterator(); ++it)
    last_goal_before = std::max<std::uint64_t>(last_goal_before, std::stoull((*it)[1]));
  const std::string restarted_text = ReadText(out / "restarted.log");
  const std::regex taken(R"(robot_agent \d+: goal (\d+) \()");
  for (auto it = std::sregex_iterator(restarted_text.begin(), restarted_text.end(), taken);
       it != std::sregex_iterator(); ++it)
    EXPECT_GT(std::stoull((*it)[1]), last_goal_before) << "a stale goal was followed";
  EXPECT_TRUE(NoProcessOfDomain(domain));
}

TEST(SimCli, CtrlCStopsEveryProcessAndKeepsTheMap) {
  const fs::path out = OutDir("interrupted");
  const std::uint32_t domain = RandomDomain();
  cli::ChildProcess sim("fleetmap sim", SimArgv(out, domain), (out / "sim.log").string());
  // Wait for the first integrated regions, then interrupt mid-run.
  for (int i = 0; i < 300 && ReadText(out / "sim.log").find("regions") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  sim.Signal(SIGINT);
  const auto status = sim.WaitFor(std::chrono::seconds(60));
  ASSERT_TRUE(status.has_value()) << "fleetmap sim did not stop after SIGINT";
  EXPECT_EQ(*status, 1);
  const json m = ReadJson(out / "metrics.json");
  EXPECT_EQ(m.value("outcome", ""), "NOK");
  EXPECT_EQ(m.value("reason", ""), "interrupted");
  EXPECT_TRUE(m["processes"].value("interrupted", false));
  EXPECT_GT(m.value("explored_area_m2", 0.0), 0.0) << "the map so far must be kept";
  EXPECT_TRUE(NoProcessOfDomain(domain));
}

TEST(SimCli, BadFlagsExitWithStatusTwoAndSayWhy) {
  const fs::path out = OutDir("bad_flags");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--world", kWorld, "--robots", "0"}, "--robots"},
      {{"--world", "/nonexistent/w.yaml", "--robots", "2"}, "/nonexistent/w.yaml"},
      {{"--world", kWorld, "--domain", "999"}, "--domain"},
      {{}, "--world FILE or --scenario FILE is required"},
      {{"--scenario", "/nonexistent/s.yaml"}, "/nonexistent/s.yaml"},
      // A flag wins over the scenario file (this one's robots: 3).
      {{"--scenario", kScenario, "--robots", "0"}, "--robots must be in 1..64"},
  };
  int i = 0;
  for (const auto& [flags, expected] : cases) {
    std::vector<std::string> argv = {FLEETMAP_BINARY, "sim", "--out", (out / "x").string()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    const fs::path log = out / ("case" + std::to_string(i++) + ".log");
    cli::ChildProcess sim("fleetmap sim", argv, log.string());
    const auto status = sim.WaitFor(std::chrono::seconds(30));
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 2) << ReadText(log);
    EXPECT_NE(ReadText(log).find(expected), std::string::npos) << ReadText(log);
  }
}

}  // namespace
}  // namespace fleetmap
