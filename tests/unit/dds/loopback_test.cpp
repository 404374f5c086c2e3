// Integration: two participants in this one process, on a per-process domain id, with the
// loopback-only profile of config/dds/fastdds_profiles.xml. A VisibilityRegion written by one
// arrives at the other and converts back equal; a late-joining reader still gets the regions
// written before it existed (TRANSIENT_LOCAL); and every UDP socket the participants open is
// bound to loopback (or a multicast group), none to 0.0.0.0 or the machine's real interface. Every
// wait is bounded (a few seconds), then the test fails.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/dds/domain_ports.hpp"
#include "shared/dds/endpoints.hpp"
#include "shared/dds/participant.hpp"
#include "shared/dds/topics.hpp"
#include "tests/test_domains.hpp"
#include "tests/unit/dds/sample_messages.hpp"

namespace fleetmap::dds {
namespace {

using namespace std::chrono_literals;

constexpr auto kWait = 5s;

ParticipantOptions LoopbackOptions() {
  ParticipantOptions options;
  const test::TestDomainRange& range = test::TestDomains("dds_loopback_test");
  options.domain_id = range.first + static_cast<std::uint32_t>(getpid()) % range.count;
  options.profiles_file =
      std::string(FLEETMAP_SOURCE_DIR) + "/" + std::string(kProfilesFileRelative);
  return options;
}

// Problem 6 of docs/benchmark.md: a plain socket on the domain's discovery port (as any process's
// ephemeral port may be) left Fast DDS deaf without a word; the participant now refuses.
TEST(DdsLoopbackTest, AHeldDiscoveryPortIsAClearErrorNotADeafParticipant) {
  const ParticipantOptions options = LoopbackOptions();
  const std::uint32_t port = DiscoveryPort(options.domain_id);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0)
      << "port " << port << " is in use already";
  try {
    Participant deaf(options);
    ADD_FAILURE() << "a participant was created while port " << port << " was held";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("UDP port " + std::to_string(port)), std::string::npos)
        << e.what();
  }
  close(fd);
  Participant robot(options);
  Participant planner(options);
  Writer<messages::VisibilityRegion> writer(robot, kRegionTopic);
  Reader<messages::VisibilityRegion> reader(planner, kRegionTopic);
  EXPECT_TRUE(writer.WaitForReaders(1, kWait)) << "no match within 5 s once the port was free";
}

TEST(DdsLoopbackTest, RegionArrivesAndConvertsBackEqual) {
  Participant robot(LoopbackOptions());
  Participant planner(LoopbackOptions());
  Writer<messages::VisibilityRegion> writer(robot, kRegionTopic);
  Reader<messages::VisibilityRegion> reader(planner, kRegionTopic);
  ASSERT_TRUE(writer.WaitForReaders(1, kWait))
      << "no match within 5 s on domain " << robot.DomainId();
  const auto sent = testing::SampleRegion(4);
  writer.Write(sent);
  const auto received = reader.TakeWithin(kWait);
  ASSERT_TRUE(received.has_value()) << "no sample within 5 s";
  ASSERT_TRUE(received->Ok()) << ToString(received->status);
  testing::ExpectEqual(sent, received->value);
  EXPECT_FALSE(reader.Take().has_value());
}

TEST(DdsLoopbackTest, LateReaderGetsEarlierRegionsInOrder) {
  Participant robot(LoopbackOptions());
  Writer<messages::VisibilityRegion> writer(robot, kRegionTopic);
  for (std::uint64_t seq = 1; seq <= 3; ++seq) {
    auto region = testing::SampleRegion(7);
    region.sequence = seq;
    writer.Write(region);
  }
  Participant planner(LoopbackOptions());
  Reader<messages::VisibilityRegion> reader(planner, kRegionTopic);
  for (std::uint64_t seq = 1; seq <= 3; ++seq) {
    const auto received = reader.TakeWithin(kWait);
    ASSERT_TRUE(received.has_value()) << "region " << seq << " missing";
    ASSERT_TRUE(received->Ok());
    EXPECT_EQ(received->value.sequence, seq);
    EXPECT_EQ(received->value.robot_id, 7u);
  }
}

TEST(DdsLoopbackTest, LargeMapUpdateReachesALateReader) {
  // About 0.5 MB: far above one UDP datagram and the type's preallocation-free history.
  messages::MapUpdate sent = testing::SampleMapUpdate();
  const auto ring = testing::SquareWithHoles().outer;
  for (int p = 0; p < 40; ++p) {
    messages::MapPolygon polygon;
    for (int i = 0; i < 500; ++i) {
      const double angle = 2.0 * 3.14159265358979 * i / 500.0;
      polygon.polygon.outer.vertices.push_back({p + std::cos(angle), std::sin(angle)});
      polygon.polygon.outer.kinds.push_back(ring.kinds[static_cast<std::size_t>(i) % 4]);
    }
    polygon.robot_id = static_cast<std::uint32_t>(p);
    sent.polygons.push_back(std::move(polygon));
  }
  Participant planner(LoopbackOptions());
  Writer<messages::MapUpdate> writer(planner, kMapTopic);
  writer.Write(sent);
  Participant viewer(LoopbackOptions());
  Reader<messages::MapUpdate> reader(viewer, kMapTopic);
  const auto received = reader.TakeWithin(kWait);
  ASSERT_TRUE(received.has_value()) << "no MapUpdate within 5 s";
  ASSERT_TRUE(received->Ok());
  testing::ExpectEqual(sent, received->value);
}

// The local addresses of this process's UDP sockets ("a.b.c.d"), from /proc (Linux): sockets
// bound to 127.0.0.1 or to a multicast group stay on loopback; 0.0.0.0 or a real interface's
// address would not (that is what Fast DDS' builtin transports open).
std::vector<std::string> OwnUdpAddresses() {
  std::set<std::string> inodes;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code error;
    const auto target = std::filesystem::read_symlink(entry.path(), error).string();
    if (!error && target.rfind("socket:[", 0) == 0)
      inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> addresses;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::vector<std::string> f{std::istream_iterator<std::string>(fields), {}};
      if (f.size() < 10 || inodes.count(f[9]) == 0) continue;
      if (std::string(table).back() == '6') {
        addresses.push_back("udp6:" + f[1]);
        continue;
      }
      const auto ip = static_cast<std::uint32_t>(std::stoul(f[1].substr(0, 8), nullptr, 16));
      addresses.push_back(std::to_string(ip & 0xFF) + "." + std::to_string((ip >> 8) & 0xFF) + "." +
                          std::to_string((ip >> 16) & 0xFF) + "." + std::to_string(ip >> 24));
    }
  }
  return addresses;
}

TEST(DdsLoopbackTest, EveryUdpSocketIsOnLoopbackOrMulticast) {
  Participant robot(LoopbackOptions());
  Participant planner(LoopbackOptions());
  Writer<messages::VisibilityRegion> writer(robot, kRegionTopic);
  Reader<messages::VisibilityRegion> reader(planner, kRegionTopic);
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  const auto addresses = OwnUdpAddresses();
  ASSERT_FALSE(addresses.empty()) << "no UDP socket found: the UDPv4 transport is not in use";
  for (const auto& address : addresses) {
    const bool multicast = address.rfind("239.", 0) == 0;
    EXPECT_TRUE(address == "127.0.0.1" || multicast) << "socket bound to " << address;
  }
}

}  // namespace
}  // namespace fleetmap::dds
