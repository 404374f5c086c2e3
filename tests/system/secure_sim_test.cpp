// DDS-Security end to end (issue 5, part 5; docs/security.md): a keystore made by
// scripts/make-keystore.sh at test time (private keys are never committed), a secure
// `fleetmap sim` (planner and three agents with their own identities) on the small KTH floor.
// - A participant without credentials on the same domain receives nothing and injects nothing,
//   while an observer with credentials does receive (so the silence is the security's doing).
// - Robot 2's credentials cannot publish as robot 3: a writer in robot_3's partition is refused
//   by access control (and the security log says so); robot 3's id sent from robot 2's own
//   partition is rejected by the planner; a writer that moves to robot_3's partition after it
//   was admitted is not trusted either. The run still ends OK and none of it is integrated.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shared/dds/endpoints.hpp"
#include "shared/dds/participant.hpp"
#include "shared/dds/security.hpp"
#include "shared/dds/topics.hpp"
#include "tests/system/system_test_files.hpp"
#include "tools/fleetmap/child_process.hpp"

namespace fleetmap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using system_test::MetricsAfterExit0;
using system_test::ReadJson;
using system_test::ReadText;
using Clock = std::chrono::steady_clock;

const std::string kWorld = std::string(FLEETMAP_SOURCE_DIR) + "/config/worlds/kth/50055647.world";
const std::string kProfiles =
    std::string(FLEETMAP_SOURCE_DIR) + "/" + std::string(dds::kProfilesFileRelative);
// Sequences far above anything a real agent reaches in these runs: a region of the test's
// injectors is recognised in regions.json by them (and by its place, far outside the floor).
constexpr std::uint64_t kInjectedSequence = 900000;
constexpr double kInjectedX = 500.0;

std::uint32_t RandomDomain() { return system_test::RandomTestDomain("secure_sim_test"); }

fs::path Keystore() {
  static const fs::path dir = [] {
    const fs::path keystore = system_test::OutDir("secure", "keystore");
    cli::ChildProcess make("make-keystore",
                           {"/bin/bash", std::string(FLEETMAP_SOURCE_DIR) + "/scripts/make-keystore.sh",
                            keystore.string(), "--robots", "3", "--force"},
                           (keystore.parent_path() / "make-keystore.log").string());
    const auto status = make.WaitFor(std::chrono::seconds(60));
    EXPECT_TRUE(status.has_value() && *status == 0)
        << ReadText(keystore.parent_path() / "make-keystore.log");
    return keystore;
  }();
  return dir;
}

std::vector<std::string> SecureSimArgv(const fs::path& out, std::uint32_t domain) {
  return {FLEETMAP_BINARY, "sim", "--world", kWorld, "--robots", "3", "--out", out.string(),
          "--seed", "1", "--domain", std::to_string(domain), "--timeout", "300",
          "--no-odometry-noise", "--time-scale", "20", "--security", Keystore().string()};
}

dds::ParticipantOptions Options(std::uint32_t domain) {
  dds::ParticipantOptions options;
  options.domain_id = domain;
  options.profiles_file = kProfiles;
  return options;
}

dds::ParticipantOptions SecureOptions(std::uint32_t domain, const std::string& identity,
                                      const fs::path& log) {
  dds::ParticipantOptions options = Options(domain);
  options.security.keystore = Keystore().string();
  options.security.identity = identity;
  options.security.log_file = log.string();
  return options;
}

// A valid 1 m square region far outside the floor, of `robot_id`, with a sequence of the test.
messages::VisibilityRegion InjectedRegion(std::uint32_t robot_id, std::uint64_t sequence) {
  using geometry::EdgeKind;
  messages::VisibilityRegion r;
  r.robot_id = robot_id;
  r.sequence = sequence;
  r.pose.pose = geometry::Pose2(kInjectedX + 0.5, 0.5, 0.0);
  r.region.outer.vertices = {{kInjectedX, 0}, {kInjectedX + 1, 0}, {kInjectedX + 1, 1},
                             {kInjectedX, 1}};
  r.region.outer.kinds = {EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFull, EdgeKind::kFree};
  return r;
}

messages::RobotState InjectedState(std::uint32_t robot_id) {
  messages::RobotState s;
  s.robot_id = robot_id;
  s.pose.pose = geometry::Pose2(kInjectedX + 0.5, 0.5, 0.0);
  s.mode = messages::RobotMode::kIdle;
  return s;
}

// No region of the test's injectors in the planner's regions.json.
void ExpectNoInjectedRegion(const fs::path& out) {
  const json regions = ReadJson(out / "regions.json");
  ASSERT_TRUE(regions.is_array()) << regions.dump();
  ASSERT_GT(regions.size(), 0u);
  for (const json& r : regions) {
    EXPECT_LT(r.value("sequence", std::uint64_t{0}), kInjectedSequence) << r.dump();
    EXPECT_LT(r["pose"][0].get<double>(), kInjectedX - 100.0) << r.dump();
  }
}

void ExpectRunOk(const json& m) {
  ASSERT_TRUE(m.contains("processes")) << m.dump();
  EXPECT_EQ(m.value("outcome", ""), "OK") << m.value("reason", "");
  EXPECT_GE(m.value("coverage", 0.0), 0.98);
  EXPECT_EQ(m["processes"]["agent_exits"], json({0, 0, 0}));
}

// Counts the samples of one topic, in the default partition and in robot_*, that come from
// writers other than `own` (the intruder's own writers match its own readers).
template <typename Message>
struct Tap {
  Tap(dds::Participant& p, const dds::TopicInfo& topic)
      : plain(p, topic), robots(p, topic, std::string(dds::kAllRobotsPartition)) {}
  void Drain(const std::vector<std::uint64_t>& own) {
    for (auto* reader : {&plain, &robots}) {
      while (auto in = reader->TakeFromWriter()) {
        if (std::find(own.begin(), own.end(), in->writer_key) == own.end()) ++samples;
      }
    }
  }
  int Matched() const { return plain.MatchedWriters() + robots.MatchedWriters(); }
  dds::Reader<Message> plain;
  dds::Reader<Message> robots;
  std::size_t samples = 0;
};

template <typename Message>
std::uint64_t KeyOf(const dds::Writer<Message>& writer) {
  return dds::WriterKey(writer.Raw().get_instance_handle());
}

TEST(SecureSim, AnUnauthenticatedParticipantReceivesNothingAndInjectsNothing) {
  const fs::path out = system_test::OutDir("secure", "unauthenticated");
  const std::uint32_t domain = RandomDomain();
  // Without credentials: readers of every topic, writers of robot 1's region and state in the
  // default partition and in robot_1's.
  dds::Participant intruder(Options(domain));
  Tap<messages::VisibilityRegion> regions(intruder, dds::kRegionTopic);
  Tap<messages::RobotState> states(intruder, dds::kStateTopic);
  Tap<messages::GoalAssignment> assignments(intruder, dds::kAssignmentTopic);
  Tap<messages::MapUpdate> maps(intruder, dds::kMapTopic);
  Tap<messages::PlannerStatus> statuses(intruder, dds::kStatusTopic);
  dds::Writer<messages::VisibilityRegion> fake_region(intruder, dds::kRegionTopic);
  dds::Writer<messages::VisibilityRegion> fake_region_1(intruder, dds::kRegionTopic,
                                                        dds::RobotPartition(1));
  dds::Writer<messages::RobotState> fake_state(intruder, dds::kStateTopic);
  dds::Writer<messages::RobotState> fake_state_1(intruder, dds::kStateTopic,
                                                 dds::RobotPartition(1));
  // The control: an observer with credentials on the same domain does receive.
  dds::Participant observer(
      SecureOptions(domain, std::string(dds::kObserverIdentity), out / "observer.security.log"));
  dds::Reader<messages::PlannerStatus> observed_status(observer, dds::kStatusTopic);
  dds::Reader<messages::VisibilityRegion> observed_regions(
      observer, dds::kRegionTopic, std::string(dds::kAllRobotsPartition));

  cli::ChildProcess sim("fleetmap sim", SecureSimArgv(out, domain), (out / "sim.log").string());
  const std::vector<std::uint64_t> own = {KeyOf(fake_region), KeyOf(fake_region_1),
                                          KeyOf(fake_state), KeyOf(fake_state_1)};
  std::size_t observed = 0;
  std::size_t observed_region_samples = 0;
  int observer_status_writers = 0;  // the most planner status writers the observer matched
  // Matched endpoints beyond the intruder's own: each fake writer matches its one tap reader
  // (default partition, robot_1 in robot_*), nothing else may match.
  int extra_matched = 0;
  std::uint64_t sequence = kInjectedSequence;
  std::optional<int> status;
  const auto deadline = Clock::now() + std::chrono::minutes(3);
  while (!(status = sim.Poll()) && Clock::now() < deadline) {
    for (auto* w : {&fake_region, &fake_region_1}) w->Write(InjectedRegion(1, ++sequence));
    for (auto* w : {&fake_state, &fake_state_1}) w->Write(InjectedState(1));
    regions.Drain(own);
    states.Drain(own);
    assignments.Drain(own);
    maps.Drain(own);
    statuses.Drain(own);
    while (observed_status.Take()) ++observed;
    observer_status_writers = std::max(observer_status_writers, observed_status.MatchedWriters());
    while (observed_regions.Take()) ++observed_region_samples;
    extra_matched = std::max(
        {extra_matched, regions.Matched() - 2, states.Matched() - 2, assignments.Matched(),
         maps.Matched(), statuses.Matched(), fake_region.MatchedReaders() - 1,
         fake_region_1.MatchedReaders() - 1, fake_state.MatchedReaders() - 1,
         fake_state_1.MatchedReaders() - 1});
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(status.has_value()) << "fleetmap sim did not end within 3 minutes";
  if (!status) sim.Stop(std::chrono::seconds(10));
  EXPECT_EQ(regions.samples + states.samples + assignments.samples + maps.samples +
                statuses.samples,
            0u)
      << "regions " << regions.samples << ", states " << states.samples << ", assignments "
      << assignments.samples << ", maps " << maps.samples << ", statuses " << statuses.samples;
  EXPECT_EQ(extra_matched, 0) << "an endpoint without credentials matched a fleet endpoint";
  const json m = MetricsAfterExit0(sim, out);
  ExpectRunOk(m);
  EXPECT_GT(observed, 0u) << "the observer with credentials received no status (status writers "
                          << "matched: " << observer_status_writers << ")";
  EXPECT_GT(observed_region_samples, 0u) << "the observer with credentials received no region";
  ExpectNoInjectedRegion(out);
  const json planner = ReadJson(out / "planner.json");
  EXPECT_EQ(planner["samples"].value("rejected", 1), 0) << planner["samples"].dump();
  EXPECT_EQ(planner["samples"].value("wrong_partition", 1), 0) << planner["samples"].dump();
  EXPECT_GT(sequence - kInjectedSequence, 10u) << "the injector should have written during the run";
  EXPECT_NE(ReadText(out / "logs" / "central_planner.log").find("failed DDS-Security authentication"),
            std::string::npos)
      << "the planner should log the participant it refused";
}

TEST(SecureSim, RobotTwosCredentialsCannotPublishAsRobotThree) {
  const fs::path out = system_test::OutDir("secure", "spoofing");
  const std::uint32_t domain = RandomDomain();
  const fs::path spoofer_log = out / "spoofer.security.log";
  dds::Participant spoofer(SecureOptions(domain, dds::RobotIdentity(2), spoofer_log));

  // 1. A writer in robot_3's partition: access control refuses it where it is created.
  EXPECT_THROW(dds::Writer<messages::VisibilityRegion>(spoofer, dds::kRegionTopic,
                                                       dds::RobotPartition(3)),
               dds::DdsError);
  EXPECT_THROW(dds::Writer<messages::RobotState>(spoofer, dds::kStateTopic,
                                                 dds::RobotPartition(3)),
               dds::DdsError);
  // The plugin writes its log from a thread of its own.
  std::string denial;
  for (int i = 0; i < 50 && denial.find("robot_3") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    denial = ReadText(spoofer_log);
  }
  EXPECT_NE(denial.find("robot_3 partition not found in rule"), std::string::npos)
      << "security log: " << denial;

  // 2. Robot 2's own partition, robot 3's id in the data: admitted by DDS, refused by the
  //    planner (the writer's partition binds the id). On a participant of its own, made anew
  //    when the planner's reader never matches its writer (the Fast DDS 2.9.1 flake below,
  //    seen with this writer on a clean-clone CI run, 21 Dec 2026).
  std::unique_ptr<dds::Participant> poser;
  std::unique_ptr<dds::Writer<messages::VisibilityRegion>> own_partition;
  std::unique_ptr<dds::Writer<messages::RobotState>> own_partition_state;
  const auto make_poser = [&] {
    own_partition.reset();  // before their participant
    own_partition_state.reset();
    poser = std::make_unique<dds::Participant>(
        SecureOptions(domain, dds::RobotIdentity(2), out / "poser.security.log"));
    own_partition = std::make_unique<dds::Writer<messages::VisibilityRegion>>(
        *poser, dds::kRegionTopic, dds::RobotPartition(2));
    own_partition_state = std::make_unique<dds::Writer<messages::RobotState>>(
        *poser, dds::kStateTopic, dds::RobotPartition(2));
  };
  make_poser();
  // 3. A writer admitted in robot_2's partition that moves to robot_3's afterwards (a
  //    participant of its own, so that only its Publisher moves).
  std::unique_ptr<dds::Participant> mover;
  std::unique_ptr<dds::Writer<messages::VisibilityRegion>> moved_writer;
  const auto make_mover = [&] {
    moved_writer.reset();  // before its participant
    mover = std::make_unique<dds::Participant>(
        SecureOptions(domain, dds::RobotIdentity(2), out / "mover.security.log"));
    moved_writer = std::make_unique<dds::Writer<messages::VisibilityRegion>>(
        *mover, dds::kRegionTopic, dds::RobotPartition(2));
  };
  make_mover();

  cli::ChildProcess sim("fleetmap sim", SecureSimArgv(out, domain), (out / "sim.log").string());
  // The run lasts about 12 s, so the attempts are short: 8 s for the first (the planner's
  // start included), 4 s for each of up to four new participants.
  bool poser_matched = own_partition->WaitForReaders(1, std::chrono::seconds(8));
  for (int attempt = 1; attempt < 5 && !poser_matched; ++attempt) {
    make_poser();
    poser_matched = own_partition->WaitForReaders(1, std::chrono::seconds(4));
  }
  ASSERT_TRUE(poser_matched)
      << "the planner's region reader matched none of five participants' robot-2 writers";
  // With DDS-Security, Fast DDS 2.9.1 now and then never matches one writer with the planner's
  // region reader (docs/several_hosts.md); the agents then recreate their participant, and so
  // does this test (what it checks is the planner's refusal of a moved writer, not that).
  for (int attempt = 1; attempt < 3 && !moved_writer->WaitForReaders(1, std::chrono::seconds(10));
       ++attempt)
    make_mover();
  dds::Writer<messages::VisibilityRegion>& moved = *moved_writer;
  ASSERT_TRUE(moved.WaitForReaders(1, std::chrono::seconds(10)))
      << "the planner's region reader matched none of three participants' writers";
  {
    auto* publisher = const_cast<eprosima::fastdds::dds::Publisher*>(moved.Raw().get_publisher());
    eprosima::fastdds::dds::PublisherQos qos = publisher->get_qos();
    qos.partition().clear();
    qos.partition().push_back(dds::RobotPartition(3).c_str());
    // Whether Fast DDS takes the change or refuses it, no sample of it may be integrated.
    (void)publisher->set_qos(qos);
  }
  std::uint64_t sequence = kInjectedSequence;
  std::optional<int> status;
  const auto deadline = Clock::now() + std::chrono::minutes(5);
  while (!(status = sim.Poll()) && Clock::now() < deadline) {
    own_partition->Write(InjectedRegion(3, ++sequence));
    own_partition_state->Write(InjectedState(3));
    moved.Write(InjectedRegion(3, ++sequence));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const json m = MetricsAfterExit0(sim, out);
  ExpectRunOk(m);
  ExpectNoInjectedRegion(out);
  const json planner = ReadJson(out / "planner.json");
  EXPECT_GE(planner["samples"].value("wrong_partition", 0), 2) << planner["samples"].dump();
  const std::string planner_log = ReadText(out / "logs" / "central_planner.log");
  EXPECT_NE(planner_log.find("rejected (security): it claims robot 3 but its writer was admitted "
                             "to [robot_2], not robot_3"),
            std::string::npos);
  // The writer that moved: access control denies its new partition on the planner's side (the
  // security log says so), and the planner refuses its samples.
  EXPECT_NE(planner_log.find("its writer changed partitions after access control admitted it"),
            std::string::npos);
  const std::string planner_security = ReadText(out / "logs" / "central_planner.security.log");
  EXPECT_NE(planner_security.find("check_remote_datawriter : robot_3 partition not found in rule"),
            std::string::npos)
      << planner_security;
}

TEST(SecureSim, AMissingKeystoreIsASetUpErrorNamingIt) {
  const fs::path out = system_test::OutDir("secure", "no_keystore");
  const fs::path missing = out / "no-such-keystore";
  cli::ChildProcess planner("central_planner",
                            {CENTRAL_PLANNER, "--robots", "1", "--domain", "230", "--security",
                             missing.string()},
                            (out / "planner.log").string());
  const auto status = planner.WaitFor(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_NE(ReadText(out / "planner.log").find(missing.string()), std::string::npos)
      << ReadText(out / "planner.log");
}

}  // namespace
}  // namespace fleetmap
