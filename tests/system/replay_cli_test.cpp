// The replay backend end to end (issue 4, section 2): a real robot_agent process replays a real
// CARMEN log (Radish ACES) through its pipeline and publishes regions over Fast DDS; a real
// central_planner in --map-only mode integrates them into the map and ends OK when the agent
// reports its log done. And the agent re-publishes a region the planner has not acknowledged:
// here the test itself is the planner, a real DDS participant whose status withholds the
// acknowledgement.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>

#include "shared/dds/endpoints.hpp"
#include "shared/dds/participant.hpp"
#include "shared/dds/topics.hpp"
#include "tests/system/system_test_files.hpp"
#include "tools/fleetmap/child_process.hpp"

namespace fleetmap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

const std::string kSource = FLEETMAP_SOURCE_DIR;
const std::string kLog = kSource + "/tests/data/laser/aces-corrected.log.gz";

fs::path OutDir(const std::string& name) { return system_test::OutDir("replay", name); }
std::uint32_t RandomDomain() { return system_test::RandomTestDomain("replay_cli_test"); }
using system_test::ReadJson;
using system_test::ReadText;

struct ReplayOutputs {
  json agent;
  json map;
  json planner;
};

// central_planner --map-only and robot_agent --backend replay on the first 200 ACES frames.
ReplayOutputs RunReplay(const std::string& name, const std::vector<std::string>& agent_flags) {
  const fs::path out = OutDir(name);
  const std::string domain = std::to_string(RandomDomain());
  cli::ChildProcess planner("central_planner",
                            {CENTRAL_PLANNER, "--map-only", "--robots", "1", "--domain", domain,
                             "--out", (out / "planner").string()},
                            (out / "planner.log").string());
  std::vector<std::string> argv = {ROBOT_AGENT, "--robot-id", "1", "--backend", "replay",
                                   "--log", kLog, "--max-frames", "200", "--time-scale", "200",
                                   "--domain", domain, "--out", out.string()};
  argv.insert(argv.end(), agent_flags.begin(), agent_flags.end());
  cli::ChildProcess agent("robot_agent", argv, (out / "agent.log").string());
  const auto agent_status = agent.WaitFor(std::chrono::minutes(5));
  EXPECT_TRUE(agent_status.has_value()) << "robot_agent did not end";
  EXPECT_EQ(agent_status.value_or(-1), 0) << ReadText(out / "agent.log");
  const auto planner_status = planner.WaitFor(std::chrono::minutes(1));
  EXPECT_TRUE(planner_status.has_value()) << "central_planner did not end";
  EXPECT_EQ(planner_status.value_or(-1), 0) << ReadText(out / "planner.log");
  return {ReadJson(out / "agent_1.json"), ReadJson(out / "planner" / "map.json"),
          ReadJson(out / "planner" / "planner.json")};
}

TEST(ReplayCli, APlannerInMapOnlyModeBuildsTheMapOfAReplayedLog) {
  const ReplayOutputs matched = RunReplay("aces", {});
  EXPECT_EQ(matched.agent.value("backend", ""), "replay");
  EXPECT_GE(matched.agent.value("sensing_operations", 0), 10);
  EXPECT_GT(matched.agent.value("map_version", 0), 0) << "the agent matched against the map";
  EXPECT_GE(matched.map["polygons"].size(), 1u);
  EXPECT_EQ(matched.planner.value("outcome", ""), "OK") << matched.planner.dump();
  EXPECT_GE(matched.planner.value("regions_integrated", 0),
            matched.agent.value("sensing_operations", 0));
  // Mean distance to the log's corrected pose at the sensing operations, Pioneer-class
  // odometry noise drawn on the logged motion; the replay waits for the planner's map after
  // each region, so the run does not depend on the machine's speed. Measured (13 Dec 2026):
  // 2.50 m with matching, 11.0 m dead-reckoned (docs/measurements.md).
  const ReplayOutputs dead_reckoned = RunReplay("aces_no_matching", {"--no-matching"});
  const double with = matched.agent.value("localization_error_m", 100.0);
  const double without = dead_reckoned.agent.value("localization_error_m", 0.0);
  EXPECT_LT(with, 0.5 * without) << "matching must beat dead reckoning on a real log";
}

// The test as the planner: a real DDS participant reading regions and writing statuses, and a
// real robot_agent process (sim backend, two rooms) on the same fresh domain.
struct TestPlanner {
  TestPlanner(const fs::path& out, std::uint32_t domain, const std::string& idle_timeout_s)
      : participant(Options(domain)),
        regions(participant, dds::kRegionTopic),
        status(participant, dds::kStatusTopic),
        agent("robot_agent",
              {ROBOT_AGENT, "--robot-id", "1", "--world",
               kSource + "/config/worlds/two_rooms.yaml", "--domain", std::to_string(domain),
               "--out", out.string(), "--idle-timeout", idle_timeout_s},
              (out / "agent.log").string()) {}
  static dds::ParticipantOptions Options(std::uint32_t domain) {
    dds::ParticipantOptions options;
    options.domain_id = domain;
    options.profiles_file = kSource + "/" + std::string(dds::kProfilesFileRelative);
    return options;
  }
  dds::Participant participant;
  dds::Reader<messages::VisibilityRegion> regions;
  dds::Writer<messages::PlannerStatus> status;
  cli::ChildProcess agent;
};

// A status of a planner exploring that has no region of robot 1 (acknowledges none), or has
// `regions` of them up to sequence `last`.
messages::PlannerStatus ExploringStatus(std::uint32_t regions = 0, std::uint64_t last = 0) {
  messages::PlannerStatus s;
  s.state = messages::PlannerState::kExploring;
  s.robots = {{1, last, regions, 0.0, messages::RobotMode::kIdle}};
  return s;
}

TEST(ReplayCli, ARegionThePlannerDoesNotAcknowledgeIsPublishedAgain) {
  const fs::path out = OutDir("resend");
  TestPlanner test(out, RandomDomain(), "60");
  auto& regions = test.regions;
  auto& status = test.status;
  auto& agent = test.agent;
  const messages::PlannerStatus withholding = ExploringStatus();
  std::vector<std::pair<std::uint64_t, std::chrono::steady_clock::time_point>> seen;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (seen.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    status.Write(withholding);
    if (auto r = regions.TakeWithin(500ms); r && r->Ok())
      seen.emplace_back(r->value.sequence, std::chrono::steady_clock::now());
  }
  ASSERT_EQ(seen.size(), 2u) << ReadText(out / "agent.log");
  EXPECT_EQ(seen[0].first, 0u);
  EXPECT_EQ(seen[1].first, 0u) << "the same region, published again";
  EXPECT_GE(seen[1].second - seen[0].second, 4s) << "after the re-publication delay (5 s)";

  // Acknowledged: nothing more is re-published; then the finished run ends the agent.
  const messages::PlannerStatus acknowledging = ExploringStatus(1, 0);
  bool again = false;
  for (auto until = std::chrono::steady_clock::now() + 7s;
       std::chrono::steady_clock::now() < until;) {
    status.Write(acknowledging);
    if (auto r = regions.TakeWithin(500ms); r && r->Ok()) again = true;
  }
  EXPECT_FALSE(again) << "an acknowledged region was published again";
  messages::PlannerStatus finished = acknowledging;
  finished.state = messages::PlannerState::kFinishedOk;
  status.Write(finished);
  const auto exit = agent.WaitFor(30s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(*exit, 0) << ReadText(out / "agent.log");
  EXPECT_GE(ReadJson(out / "agent_1.json").value("regions_resent", 0), 1);
}

// The agent's escalation when the planner is heard but acknowledges none of its regions
// (robot_agent/node/agent_node.cpp, ResendUnacknowledged): re-publication, then a new region
// writer, then a new participant; the regions keep coming, in order, from each new writer.
// Then a planner that falls silent (RecoverFromPlannerSilence): one more new participant.
TEST(ReplayCli, APlannerThatAcknowledgesNothingMakesTheAgentRecreateItsWriterThenItsParticipant) {
  const fs::path out = OutDir("link_recovery");
  TestPlanner test(out, RandomDomain(), "90");
  auto& regions = test.regions;
  auto& status = test.status;
  auto& agent = test.agent;
  const messages::PlannerStatus withholding = ExploringStatus();
  std::vector<std::uint64_t> writers;  // distinct writers of region 0, in order of arrival
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (writers.size() < 3 && std::chrono::steady_clock::now() < deadline) {
    status.Write(withholding);
    std::this_thread::sleep_for(250ms);
    while (auto in = regions.TakeFromWriter()) {
      if (!in->result.Ok()) continue;
      EXPECT_EQ(in->result.value.sequence, 0u);
      if (std::find(writers.begin(), writers.end(), in->writer_key) == writers.end())
        writers.push_back(in->writer_key);
    }
  }
  ASSERT_EQ(writers.size(), 3u) << "region 0 should come from the first writer, a recreated "
                                   "one and one of a new participant: "
                                << ReadText(out / "agent.log");

  // Acknowledged: the ladder stops; the old participant's writers are gone; the run ends.
  const messages::PlannerStatus acknowledging = ExploringStatus(1, 0);
  for (auto until = std::chrono::steady_clock::now() + 6s;
       std::chrono::steady_clock::now() < until;) {
    status.Write(acknowledging);
    std::this_thread::sleep_for(250ms);
  }
  EXPECT_EQ(regions.MatchedWriters(), 1) << "only the new participant's region writer";

  // A planner heard before and then silent for 10 s: yet another participant (as after a
  // planner restart that one agent never matched), and the finished run still ends the agent.
  std::this_thread::sleep_for(13s);
  messages::PlannerStatus finished = acknowledging;
  finished.state = messages::PlannerState::kFinishedOk;
  std::optional<int> exit;
  for (auto until = std::chrono::steady_clock::now() + 30s;
       !(exit = agent.Poll()) && std::chrono::steady_clock::now() < until;) {
    status.Write(finished);
    std::this_thread::sleep_for(250ms);
  }
  ASSERT_TRUE(exit.has_value()) << ReadText(out / "agent.log");
  EXPECT_EQ(*exit, 0) << ReadText(out / "agent.log");
  const json report = ReadJson(out / "agent_1.json");
  EXPECT_EQ(report["link_recoveries"],
            json({{"region_writers", 1}, {"participants", 2}, {"interface_changes", 0}}))
      << report.dump();
  const std::string log = ReadText(out / "agent.log");
  EXPECT_NE(log.find("region writer recreated"), std::string::npos) << log;
  EXPECT_NE(log.find("the planner still acknowledges no region; DDS participant recreated (1 "
                     "of at most 3)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the planner has been silent for 1"), std::string::npos) << log;
  EXPECT_NE(log.find("DDS participant recreated (2 of at most 3)"), std::string::npos) << log;
}

TEST(ReplayCli, BadReplayFlagsExitWithStatusTwoAndSayWhy) {
  const fs::path out = OutDir("bad_flags");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--backend", "replay"}, "--log is required"},
      {{"--backend", "replay", "--log", kSource + "/README.md"}, "no FLASER line"},
      {{"--backend", "replay", "--log", kLog, "--world", "x.yaml"}, "--world and --start"},
      {{"--backend", "sim"}, "--world is required"},
      {{"--backend", "tape"}, "--backend"},
  };
  int n = 0;
  for (const auto& [flags, message] : cases) {
    std::vector<std::string> argv = {ROBOT_AGENT, "--robot-id", "1", "--domain", "231"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    const fs::path log = out / ("case" + std::to_string(n++) + ".log");
    cli::ChildProcess agent("robot_agent", argv, log.string());
    const auto status = agent.WaitFor(30s);
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 2) << ReadText(log);
    EXPECT_NE(ReadText(log).find(message), std::string::npos) << ReadText(log);
  }
}

}  // namespace
}  // namespace fleetmap
