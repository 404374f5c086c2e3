// dds/domain_ports.hpp: the RTPS port mapping, the domains whose ports stay outside Linux's
// ephemeral range, and the two bind checks against sockets held on 127.0.0.1 (no traffic).
#include "shared/dds/domain_ports.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/test_domains.hpp"

namespace fleetmap::dds {
namespace {

// A UDP socket bound to 127.0.0.1 on an ephemeral port (shared: SO_REUSEADDR set), closed at
// the end of the scope.
class HeldPort {
 public:
  explicit HeldPort(bool shared) : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
    const int one = 1;
    if (shared) setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
    socklen_t size = sizeof(address);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
  }
  ~HeldPort() { close(fd_); }
  HeldPort(const HeldPort&) = delete;
  HeldPort& operator=(const HeldPort&) = delete;
  bool bound() const { return bound_; }
  std::uint32_t port() const { return port_; }

 private:
  int fd_;
  bool bound_ = false;
  std::uint32_t port_ = 0;
};

TEST(DomainPortsTest, DiscoveryPortFollowsTheRtpsMapping) {
  EXPECT_EQ(DiscoveryPort(0), 7400u);
  EXPECT_EQ(DiscoveryPort(191), 55150u);  // the domain of problem 6 (docs/benchmark.md)
  const auto [first, last] = DomainPortSpan(42, 3);
  EXPECT_EQ(first, 17900u);
  EXPECT_EQ(last, 17900u + 11u + 2u * 2u);  // user unicast port of participant 2
  DomainPortMapping custom;
  custom.port_base = 10000;
  custom.domain_gain = 100;
  EXPECT_EQ(DiscoveryPort(3, custom), 10300u);
}

TEST(DomainPortsTest, DomainsOutsideTheDefaultEphemeralRange) {
  const auto domains = DomainsOutsideEphemeralRange(232, 72, {32768, 60999}, {42});
  ASSERT_FALSE(domains.empty());
  EXPECT_EQ(domains.front(), 1u);
  EXPECT_TRUE(std::find(domains.begin(), domains.end(), 100u) != domains.end());
  EXPECT_TRUE(std::find(domains.begin(), domains.end(), 42u) == domains.end());
  // 101's span (32650..32803) reaches into the range, 214 starts inside it, 215 is above it,
  // and 232's span ends above 65535.
  for (std::uint32_t d : {101u, 191u, 214u, 232u})
    EXPECT_TRUE(std::find(domains.begin(), domains.end(), d) == domains.end()) << d;
  EXPECT_TRUE(std::find(domains.begin(), domains.end(), 215u) != domains.end());
  EXPECT_EQ(domains.back(), 231u);
  EXPECT_EQ(domains.size(), 99u + 17u);
  for (std::uint32_t d : domains) {
    const auto [first, last] = DomainPortSpan(d, 72);
    EXPECT_TRUE(last < 32768u || first > 60999u) << d;
  }
}

TEST(DomainPortsTest, ARangeCoveringEveryPortLeavesNoDomain) {
  EXPECT_TRUE(DomainsOutsideEphemeralRange(232, 72, {1024, 65535}, {}).empty());
}

TEST(DomainPortsTest, EphemeralRangeIsReadOrDefaulted) {
  const auto [low, high] = EphemeralPortRange();
  EXPECT_LE(low, high);
  EXPECT_GT(low, 0u);
  EXPECT_LE(high, 65535u);
}

TEST(DomainPortsTest, APlainHolderBlocksBothBinds) {
  HeldPort held(false);
  ASSERT_TRUE(held.bound());
  EXPECT_FALSE(UdpPortBindable(held.port(), true));
  EXPECT_FALSE(UdpPortBindable(held.port(), false));
}

TEST(DomainPortsTest, ASharingHolderBlocksOnlyThePlainBind) {
  HeldPort held(true);
  ASSERT_TRUE(held.bound());
  EXPECT_TRUE(UdpPortBindable(held.port(), true));
  EXPECT_FALSE(UdpPortBindable(held.port(), false));
}

TEST(DomainPortsTest, OutOfRangePortsAreNeverBindable) {
  EXPECT_FALSE(UdpPortBindable(0, true));
  EXPECT_FALSE(UdpPortBindable(70000, true));
}

TEST(DomainPortsTest, DiscoveryPortProblemNamesThePortAndWaitsForATransientHolder) {
  // A domain whose discovery port is the held one: the mapping's base is shifted onto it.
  auto held = std::make_unique<HeldPort>(false);
  ASSERT_TRUE(held->bound());
  DomainPortMapping mapping;
  mapping.port_base = held->port() - mapping.domain_gain * 3;
  const auto problem = DiscoveryPortProblem(3, mapping, 100);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("UDP port " + std::to_string(held->port())), std::string::npos)
      << *problem;
  EXPECT_NE(problem->find("domain 3"), std::string::npos) << *problem;
  held.reset();
  EXPECT_FALSE(DiscoveryPortProblem(3, mapping, 100).has_value());
}

// The test programs' own domains (tests/test_domains.hpp): no two programs share one, and each
// keeps the ports of 16 participants outside this host's ephemeral range.
TEST(TestDomainsTest, EveryRangeIsDisjointAndOutsideTheEphemeralRange) {
  const std::vector<std::uint32_t> outside =
      DomainsOutsideEphemeralRange(232, 16, EphemeralPortRange(), {42});
  std::set<std::uint32_t> taken;
  for (const test::TestDomainRange& range : test::kTestDomainRanges) {
    EXPECT_GT(range.count, 0U) << range.program;
    for (std::uint32_t domain = range.first; domain < range.first + range.count; ++domain) {
      EXPECT_TRUE(std::binary_search(outside.begin(), outside.end(), domain))
          << range.program << ": domain " << domain << " has ports in the ephemeral range";
      EXPECT_TRUE(taken.insert(domain).second) << range.program << ": domain " << domain
                                               << " belongs to another program too";
    }
  }
  EXPECT_THROW(test::TestDomains("no_such_test"), std::out_of_range);
}

}  // namespace
}  // namespace fleetmap::dds
