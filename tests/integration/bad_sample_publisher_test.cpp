// Integration: bad_sample_publisher, run as a second process, against a plain region Reader and
// a SampleValidator in this process, over real DDS on loopback (config/dds/fastdds_profiles.xml,
// a random domain id). An "agent" participant here publishes robot 3's region first, so robot 3
// is bound to its writer; the tool then sends its samples under its own id 4 and the spoofed id
// 3. Every sample the tool reports (one JSON line each) must arrive and get the reason it
// expects, the counters must add up, and the agent's next region must still be accepted.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "central_planner/core/sample_validator.hpp"
#include "shared/dds/endpoints.hpp"
#include "tests/test_domains.hpp"
#include "tests/unit/planner/input_samples.hpp"

namespace fleetmap {
namespace {

using namespace std::chrono_literals;
using std::chrono::milliseconds;

dds::ParticipantOptions LoopbackOptions(std::uint32_t domain) {
  dds::ParticipantOptions options;
  options.domain_id = domain;
  options.profiles_file =
      std::string(FLEETMAP_SOURCE_DIR) + "/" + std::string(dds::kProfilesFileRelative);
  return options;
}

std::uint32_t RandomDomain() { return test::RandomTestDomain("bad_sample_publisher_test"); }

struct Received {
  messages::VisibilityRegion region;
  std::uint64_t writer_key = 0;
};

// The next region with the key of its writer (Reader::TakeFromWriter, the planner node's path),
// waiting up to `wait`.
std::optional<Received> TakeWithKey(dds::Reader<messages::VisibilityRegion>& reader,
                                    milliseconds wait) {
  const auto deadline = std::chrono::steady_clock::now() + wait;
  for (;;) {
    if (auto in = reader.TakeFromWriter()) {
      EXPECT_TRUE(in->result.Ok()) << dds::ToString(in->result.status);
      return Received{std::move(in->result.value), in->writer_key};
    }
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return std::nullopt;
    reader.Raw().wait_for_unread_message(
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(left).count()));
  }
}

struct ToolRun {
  int exit_code = -1;
  std::vector<nlohmann::json> lines;
};

// Runs the tool; its stdout and stderr are kept as test_output/bad_samples/<name>.{jsonl,err}.
ToolRun RunTool(const std::string& arguments, const std::string& name) {
  const std::filesystem::path out = std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / "bad_samples";
  std::filesystem::create_directories(out);
  const std::string command = std::string(BAD_SAMPLE_PUBLISHER) + " " + arguments + " 2>" +
                              (out / (name + ".err")).string();
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::ofstream copy(out / (name + ".jsonl"));
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    copy << buffer.data();
    run.lines.push_back(nlohmann::json::parse(buffer.data()));
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

TEST(BadSamplePublisherTest, EveryBadSampleArrivesAndIsRejectedForItsReason) {
  const std::uint32_t domain = RandomDomain();
  dds::Participant planner(LoopbackOptions(domain));
  dds::Reader<messages::VisibilityRegion> reader(planner, dds::kRegionTopic);
  dds::Participant agent(LoopbackOptions(domain));
  dds::Writer<messages::VisibilityRegion> agent_writer(agent, dds::kRegionTopic);
  ASSERT_TRUE(agent_writer.WaitForReaders(1, 5s)) << "domain " << domain;
  planner::SampleValidator validator({{3, 4}, 0, {}});
  agent_writer.Write(planner::testing::ValidRegion(3, 0));
  const auto first = TakeWithKey(reader, 5000ms);
  ASSERT_TRUE(first.has_value()) << "the agent's region did not arrive";
  ASSERT_TRUE(validator.CheckRegion(first->region, first->writer_key).Ok());
  // The tool injects only once the planner assigns (every robot's first region bound).
  dds::Writer<messages::PlannerStatus> status(planner, dds::kStatusTopic);
  messages::PlannerStatus assigning;
  assigning.state = messages::PlannerState::kExploring;
  assigning.moving_robot = 3;
  status.Write(assigning);

  const ToolRun run =
      RunTool("--domain " + std::to_string(domain) + " --robot-id 3 --own-robot-id 4 --readers 1",
              "publisher");
  ASSERT_EQ(run.exit_code, 0) << "see test_output/bad_samples/publisher.err";
  ASSERT_EQ(run.lines.size(), 9u);
  std::vector<bool> matched(run.lines.size(), false);
  std::ofstream log(std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / "bad_samples" /
                    "verdicts.txt");
  for (std::size_t n = 0; n < run.lines.size(); ++n) {
    const auto received = TakeWithKey(reader, 5000ms);
    ASSERT_TRUE(received.has_value()) << n << " of " << run.lines.size() << " samples arrived";
    EXPECT_NE(received->writer_key, first->writer_key);
    const planner::Verdict verdict = validator.CheckRegion(received->region, received->writer_key);
    // Samples of one instance keep their order; match the first unmatched line of this sample.
    std::size_t i = 0;
    while (i < run.lines.size() &&
           (matched[i] || run.lines[i]["robot_id"] != received->region.robot_id ||
            run.lines[i]["sequence"] != received->region.sequence))
      ++i;
    ASSERT_LT(i, run.lines.size()) << "unexpected sample: " << verdict.message;
    log << run.lines[i]["kind"].get<std::string>() << ": " << ToString(verdict.reason) << " "
        << verdict.message << "\n";
    matched[i] = true;
    EXPECT_EQ(planner::ToString(verdict.reason), run.lines[i]["expected"].get<std::string>())
        << run.lines[i]["kind"] << ": " << verdict.message;
  }
  const auto& c = validator.counters();
  EXPECT_EQ(c.non_finite, 1u);
  EXPECT_EQ(c.not_simple, 1u);
  EXPECT_EQ(c.label_mismatch, 1u);
  EXPECT_EQ(c.unknown_robot, 2u);  // spoofed id and robot id 0
  EXPECT_EQ(c.stale_sequence, 2u);
  EXPECT_EQ(c.too_large, 1u);
  EXPECT_EQ(validator.Count(planner::RejectReason::kNone), 2u);  // agent's and the tool's valid

  agent_writer.Write(planner::testing::ValidRegion(3, 1));  // the gate still works for robot 3
  const auto next = TakeWithKey(reader, 5000ms);
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(validator.CheckRegion(next->region, next->writer_key).Ok());
}

TEST(BadSamplePublisherTest, ToolFailsWithoutAVictimAndOnBadFlags) {
  const ToolRun alone = RunTool(
      "--domain " + std::to_string(RandomDomain()) + " --robot-id 3 --victim-timeout-ms 300",
      "no_victim");
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_TRUE(alone.lines.empty());
  EXPECT_EQ(RunTool("--robot-id 3", "no_domain").exit_code, 2);  // --domain missing
}

}  // namespace
}  // namespace fleetmap
