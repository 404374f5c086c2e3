#pragma once
// What the system tests share: a fresh output directory under test_output/GROUP/NAME, a random
// DDS domain in a test's own range (tests running in parallel must not meet), and reading the
// processes' text and JSON files, finding a fleet process of a domain in /proc, waiting for a
// `fleetmap sim` to end.
#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/test_domains.hpp"
#include "tools/fleetmap/child_process.hpp"

namespace fleetmap::system_test {

inline std::filesystem::path OutDir(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A random domain of the test program's own range (tests/test_domains.hpp).
using test::RandomTestDomain;

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return nlohmann::json::parse(in, nullptr, false);
}

// The pid of the process running `program` (central_planner, robot_agent) on the domain, with
// `--robot-id robot_id` when robot_id is not 0; 0 when there is none.
inline pid_t FleetPid(const std::string& program, std::uint32_t domain,
                      std::uint32_t robot_id = 0) {
  const std::string d = std::string("--domain") + '\0' + std::to_string(domain) + '\0';
  const std::string r = std::string("--robot-id") + '\0' + std::to_string(robot_id) + '\0';
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string cmdline = ReadText(entry.path() / "cmdline");
    if (cmdline.find(program) != std::string::npos && cmdline.find(d) != std::string::npos &&
        (robot_id == 0 || cmdline.find(r) != std::string::npos)) {
      try {
        return static_cast<pid_t>(std::stol(entry.path().filename().string()));
      } catch (const std::exception&) {
        continue;  // not a process directory
      }
    }
  }
  return 0;
}

inline pid_t AgentPid(std::uint32_t domain, std::uint32_t robot_id) {
  return FleetPid("robot_agent", domain, robot_id);
}

// No process of this domain is left (the sim must reap every child).
inline bool NoProcessOfDomain(std::uint32_t domain) {
  return FleetPid("central_planner", domain) == 0 && FleetPid("robot_agent", domain) == 0;
}

// Waits for `sim` to end (10 minutes at most), expects exit status 0 and returns its
// metrics.json (empty when it did not end, so that every check on it fails).
inline nlohmann::json MetricsAfterExit0(cli::ChildProcess& sim, const std::filesystem::path& out) {
  const auto status = sim.WaitFor(std::chrono::minutes(10));
  EXPECT_TRUE(status.has_value()) << "fleetmap sim did not end";
  if (!status) return nlohmann::json::object();
  EXPECT_EQ(*status, 0) << ReadText(out / "sim.log");
  return ReadJson(out / "metrics.json");
}

}  // namespace fleetmap::system_test
