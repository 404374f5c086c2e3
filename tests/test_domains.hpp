#pragma once
// The DDS domains each test program may use, in one table. ctest runs two test programs at once,
// so each has a range of its own (two tests on one domain once read each other's samples), and a
// random domain inside it, away from what a crashed earlier run may have left behind.
//
// Every range lies outside Linux's default ephemeral port range 32768-60999, in 1..100 or
// 215..231: a plain socket that any process got from that range on a domain's discovery port
// makes Fast DDS deaf on that domain (docs/benchmark.md, problem 6). 42, the fleet default and
// netns_fleet_test's domain inside its own network namespaces, is in none.
// `TestDomainsTest.EveryRangeIsDisjointAndOutsideTheEphemeralRange` checks the table against
// this host; tests/interop/tshark_topics_check.sh, a shell script, keeps its range (below) itself.
#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fleetmap::test {

struct TestDomainRange {
  std::string_view program;
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

inline constexpr std::array<TestDomainRange, 10> kTestDomainRanges{{
    {"bad_sample_publisher_test", 1, 14},
    {"replay_cli_test", 15, 14},
    {"planner_restart_test", 29, 13},
    {"planner_restart_test_killed", 43, 13},
    {"secure_sim_test", 56, 12},
    {"dds_loopback_test", 68, 12},
    {"sim_cli_test", 80, 21},
    {"echo_cli_test", 215, 8},
    {"cyclone_interop_test", 223, 4},
    {"tshark_topics_check", 227, 5},
}};

// The range of `program`; throws std::out_of_range for a program the table does not name.
inline const TestDomainRange& TestDomains(std::string_view program) {
  for (const TestDomainRange& range : kTestDomainRanges)
    if (range.program == program) return range;
  throw std::out_of_range("tests/test_domains.hpp names no range for " + std::string(program));
}

// A random domain in the range of `program`.
inline std::uint32_t RandomTestDomain(std::string_view program) {
  const TestDomainRange& range = TestDomains(program);
  return range.first + std::random_device{}() % range.count;
}

}  // namespace fleetmap::test
