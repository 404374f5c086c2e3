// Issue 5, planner restart (section 2, "what must show"): the planner of a real `fleetmap sim`
// (three robot_agent processes, Fast DDS on loopback) is killed with SIGKILL twice, at random
// moments; the sim starts it again on its journal each time. The run must end OK with the map
// of an uninterrupted run with the same seed (area within 2 %), no region lost and none
// integrated twice. Localisation is exact (perfect odometry, no scan matching), so that the two
// maps can be compared: a restart changes the timing and so the order of the goals, and with
// matching on, different trajectories give different maps (in the CI run of eeb0609 one such
// run had two wall crossings and 2.4 % more area after a match slid a region past a wall;
// docs/benchmark.md, "Problems found", 1). A file that is not a journal is refused with exit status 2 and left alone.
#include <gtest/gtest.h>
#include <signal.h>

#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>

#include "tests/system/system_test_files.hpp"
#include "tools/fleetmap/child_process.hpp"

namespace fleetmap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using system_test::ReadJson;
using system_test::ReadText;

const std::string kWorld = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/50055647.world";

std::vector<std::string> SimArgv(const fs::path& out, std::uint32_t domain) {
  return {FLEETMAP_BINARY,
          "sim",
          "--world",
          kWorld,
          "--robots",
          "3",
          "--out",
          out.string(),
          "--seed",
          "1",
          "--domain",
          std::to_string(domain),
          "--timeout",
          "600",
          "--no-odometry-noise",
          "--no-matching"};
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Waits until the planner's log holds `count` lines with `what` (e.g. assignments). False
// when that never happened within a minute (the run ended first).
bool WaitForLog(const fs::path& log, const std::string& what, std::size_t count) {
  for (int i = 0; i < 1200; ++i) {
    if (Count(ReadText(log), what) >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

bool KillPlanner(std::uint32_t domain) {
  const pid_t pid = system_test::FleetPid("central_planner", domain);
  return pid > 0 && kill(pid, SIGKILL) == 0;
}

// Every region of every robot, (robot, sequence), exactly once: sequences 0 .. n-1 where n is
// the count the agent reports.
void ExpectEveryRegionOnce(const fs::path& out) {
  const json regions = ReadJson(out / "regions.json");
  std::map<std::uint32_t, std::multiset<std::uint64_t>> seen;
  for (const json& r : regions) seen[r.value("robot_id", 0u)].insert(r.value("sequence", 0ull));
  for (std::uint32_t id = 1; id <= 3; ++id) {
    const json agent = ReadJson(out / ("agent_" + std::to_string(id) + ".json"));
    const std::uint64_t published = agent.value("sensing_operations", 0ull);
    const auto& s = seen[id];
    EXPECT_EQ(s.size(), published) << "robot " << id << ": regions integrated vs published";
    for (std::uint64_t q = 0; q < published; ++q)
      EXPECT_EQ(s.count(q), 1u) << "robot " << id << " region " << q;
  }
}

TEST(PlannerRestart, KilledTwiceAtRandomMomentsTheRunResumesFromItsJournalAndEndsOk) {
  // The first kill after 2..6 goals (the journal alone), the second after the first
  // compaction and 0..3 goals more (a snapshot and the journal after it).
  std::random_device device;
  const std::size_t first_kill = 2 + device() % 5;
  const std::size_t after_compaction = device() % 4;
  std::cout << "killing the planner after goal " << first_kill << ", then " << after_compaction
            << " goal(s) after its first snapshot\n";

  const fs::path plain = system_test::OutDir("restart", "uninterrupted");
  const std::uint32_t plain_domain = system_test::RandomTestDomain("planner_restart_test");
  cli::ChildProcess reference("fleetmap sim", SimArgv(plain, plain_domain),
                              (plain / "sim.log").string());
  const json a = system_test::MetricsAfterExit0(reference, plain);

  const fs::path out = system_test::OutDir("restart", "killed_twice");
  const std::uint32_t domain = system_test::RandomTestDomain("planner_restart_test_killed");
  std::vector<std::string> argv = SimArgv(out, domain);
  argv.insert(argv.end(), {"--snapshot-every", "25"});  // compaction during the run
  cli::ChildProcess sim("fleetmap sim", argv, (out / "sim.log").string());
  const fs::path log = out / "logs" / "central_planner.log";
  EXPECT_TRUE(WaitForLog(log, " -> robot ", first_kill)) << ReadText(log);
  EXPECT_TRUE(KillPlanner(domain));
  EXPECT_TRUE(WaitForLog(log, "journal compacted", 1)) << ReadText(log);
  EXPECT_TRUE(WaitForLog(log, " -> robot ", Count(ReadText(log), " -> robot ") + after_compaction))
      << ReadText(log);
  EXPECT_TRUE(KillPlanner(domain));
  const json b = system_test::MetricsAfterExit0(sim, out);

  ASSERT_TRUE(b.contains("processes")) << b.dump();
  EXPECT_EQ(b["processes"].value("planner_restarts", 0), 2);
  EXPECT_EQ(Count(ReadText(log), "resumed from journal"), 2u) << ReadText(log);
  EXPECT_EQ(Count(ReadText(log), "resumed from journal " + (out / "planner.journal").string() +
                                     ": snapshot of generation"),
            1u)
      << "the second restart must start from a snapshot: " << ReadText(log);
  EXPECT_EQ(b.value("outcome", ""), "OK") << b.value("reason", "");
  EXPECT_GE(b.value("coverage", 0.0), 0.98);
  EXPECT_EQ(a.value("outcome", ""), "OK") << a.value("reason", "");
  const double area_a = a.value("explored_area_m2", 0.0);
  const double area_b = b.value("explored_area_m2", 0.0);
  EXPECT_NEAR(area_b, area_a, 0.02 * area_a) << "explored area, interrupted vs uninterrupted";
  EXPECT_EQ(b.value("wall_crossings", 1), 0);
  const json rejects = b.value("rejects", json::object());
  EXPECT_FALSE(rejects.empty());
  for (const auto& [reason, count] : rejects.items()) EXPECT_EQ(count.get<int>(), 0) << reason;
  ExpectEveryRegionOnce(out);
  EXPECT_TRUE(system_test::NoProcessOfDomain(domain));
}

TEST(PlannerRestart, AFileThatIsNotAJournalIsRefusedWithStatusTwoAndLeftAlone) {
  const fs::path out = system_test::OutDir("restart", "foreign_journal");
  const fs::path foreign = out / "notes.txt";
  { std::ofstream(foreign) << "not a journal\n"; }
  const std::uint32_t domain = system_test::RandomTestDomain("planner_restart_test");
  cli::ChildProcess planner("central_planner",
                            {CENTRAL_PLANNER, "--journal", foreign.string(), "--domain",
                             std::to_string(domain), "--start-timeout", "5"},
                            (out / "planner.log").string());
  const auto status = planner.WaitFor(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value()) << "central_planner did not end";
  EXPECT_EQ(*status, 2);
  const std::string text = ReadText(out / "planner.log");
  EXPECT_NE(text.find(foreign.string()), std::string::npos) << text;
  EXPECT_NE(text.find("not a fleetmap planner journal"), std::string::npos) << text;
  EXPECT_EQ(ReadText(foreign), "not a journal\n");
}

}  // namespace
}  // namespace fleetmap
