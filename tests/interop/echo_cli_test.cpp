// Integration: `fleetmap echo` against fleetmap_test_publisher in separate processes on a random
// domain id, loopback profile. Every printed line parses as JSON and equals
// message_json::ToJson of the message the publisher wrote (rebuilt from interop_samples.hpp);
// --count, --timeout, Ctrl-C, bad topic names and a missing profile file give the documented exit
// statuses. Every child has its own timeout; the test never asserts on elapsed time.
#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <vector>

#include "shared/message_json/message_json.hpp"
#include "tests/interop/child_process.hpp"
#include "tests/test_domains.hpp"
#include "tests/interop/interop_samples.hpp"

namespace fleetmap::interop {
namespace {

using message_json::Json;

int EchoDomain() { return static_cast<int>(test::RandomTestDomain("echo_cli_test")); }

std::vector<std::string> PublisherArgs(int domain, const std::string& wait_for, int readers) {
  return {FLEETMAP_TEST_PUBLISHER,
          "--domain",
          std::to_string(domain),
          "--regions",
          "3",
          "--robot-id",
          "4",
          "--map-version",
          "11",
          "--wait-for",
          wait_for,
          "--readers",
          std::to_string(readers),
          "--timeout",
          "30",
          "--linger",
          "0.5"};
}

std::vector<std::string> EchoArgs(const std::string& topic, int domain,
                                  const std::vector<std::string>& more) {
  std::vector<std::string> args{FLEETMAP_CLI, "echo", topic, "--domain", std::to_string(domain)};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(EchoCliTest, RegionsPrintAsJsonEqualToWhatWasPublished) {
  const int domain = EchoDomain();
  ChildProcess publisher(PublisherArgs(domain, "region", 1), {});
  ChildProcess echo(EchoArgs("fleetmap/robot/region", domain, {"--count", "3", "--timeout", "30"}),
                    {});
  const auto lines = Lines(echo.ReadAll());
  EXPECT_EQ(echo.Wait(), 0);
  EXPECT_EQ(publisher.Wait(), 0) << "domain " << domain;
  ASSERT_EQ(lines.size(), 3u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Json expected = message_json::ToJson(InteropRegion(4, i + 1));
    EXPECT_EQ(Json::parse(lines[i]), expected) << "line " << i << ": " << lines[i];
  }
}

TEST(EchoCliTest, ShortNamesSelectTheMapAndStatusTopics) {
  const int domain = EchoDomain();
  ChildProcess publisher(PublisherArgs(domain, "map,status", 1), {});
  ChildProcess map(EchoArgs("map", domain, {"--count", "1", "--timeout", "30"}), {});
  ChildProcess status(EchoArgs("status", domain, {"--count", "1", "--timeout", "30"}), {});
  const auto map_lines = Lines(map.ReadAll());
  const auto status_lines = Lines(status.ReadAll());
  EXPECT_EQ(map.Wait(), 0);
  EXPECT_EQ(status.Wait(), 0);
  EXPECT_EQ(publisher.Wait(), 0) << "domain " << domain;
  ASSERT_EQ(map_lines.size(), 1u);
  ASSERT_EQ(status_lines.size(), 1u);
  EXPECT_EQ(Json::parse(map_lines[0]), message_json::ToJson(InteropMap(11)));
  EXPECT_EQ(Json::parse(status_lines[0]), message_json::ToJson(InteropStatus()));
}

TEST(EchoCliTest, TimeoutWithoutSamplesExitsOneAndPrintsNothing) {
  ChildProcess echo(EchoArgs("assignment", EchoDomain(), {"--timeout", "1"}), {});
  EXPECT_EQ(echo.ReadAll(), "");
  EXPECT_EQ(echo.Wait(), 1);
}

TEST(EchoCliTest, CtrlCStopsCleanly) {
  ChildProcess echo(EchoArgs("state", EchoDomain(), {}), {}, true);
  const auto started = echo.ReadUntil("Ctrl-C stops");
  ASSERT_NE(started.find("Ctrl-C stops"), std::string::npos) << started;
  echo.Signal(SIGINT);
  const auto rest = echo.ReadAll();
  EXPECT_EQ(echo.Wait(), 1) << "no sample arrived, so NOK; a signal death would be 130";
  EXPECT_NE(rest.find("0 sample(s) printed"), std::string::npos) << rest;
}

TEST(EchoCliTest, BadTopicExitsTwoAndListsTheValidNames) {
  ChildProcess echo(EchoArgs("fleetmap/robot/regions", EchoDomain(), {}), {}, true);
  const auto out = echo.ReadAll();
  EXPECT_EQ(echo.Wait(), 2);
  EXPECT_NE(out.find("unknown topic 'fleetmap/robot/regions'"), std::string::npos) << out;
  for (const char* name :
       {"fleetmap/robot/region", "fleetmap/robot/state", "fleetmap/planner/assignment",
        "fleetmap/planner/map", "fleetmap/planner/status"}) {
    EXPECT_NE(out.find(name), std::string::npos) << name << " missing from: " << out;
  }
}

TEST(EchoCliTest, MissingProfileFileExitsTwoNamingIt) {
  ChildProcess echo(EchoArgs("map", EchoDomain(), {"--profiles", "/nonexistent/profiles.xml"}),
                    {}, true);
  const auto out = echo.ReadAll();
  EXPECT_EQ(echo.Wait(), 2);
  EXPECT_NE(out.find("/nonexistent/profiles.xml"), std::string::npos) << out;
}

}  // namespace
}  // namespace fleetmap::interop
