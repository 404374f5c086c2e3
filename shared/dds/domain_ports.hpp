#pragma once
// The UDP ports a DDS domain uses under the RTPS 2.2 well-known port mapping (section 9.6.1.1:
// PB + DG * domain + d0 for discovery multicast, + d1 + PG * participant for discovery unicast;
// Fast DDS 2.9 defaults PB 7400, DG 250, PG 2, d0 0, d1 10, d3 11), and two checks on them.
//
// Why (docs/benchmark.md, problem 6): a plain UDP socket of any process bound to a domain's
// discovery port (without SO_REUSEADDR, as every ephemeral port Linux hands out is) makes Fast
// DDS fail to open its discovery receiver there without a word, and the fleet never matches.
// Linux hands out ephemeral ports from ip_local_port_range (32768-60999 by default), which holds
// the discovery ports of domains 102..214, so `fleetmap sim` and `fleetmap bench` pick fresh
// domains outside it, and every participant checks its discovery port before it is created.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fleetmap::dds {

// Fast DDS' default port parameters (eprosima::fastrtps::rtps::PortParameters).
struct DomainPortMapping {
  std::uint32_t port_base = 7400;
  std::uint32_t domain_gain = 250;
  std::uint32_t participant_gain = 2;
  std::uint32_t offset_multicast_discovery = 0;
  std::uint32_t offset_unicast_user = 11;  // the highest offset of the four
};

// The discovery multicast port of `domain` (also bound on the unicast address by Fast DDS).
std::uint32_t DiscoveryPort(std::uint32_t domain, const DomainPortMapping& mapping = {});

// The first and last port `domain` uses with participants 0..max_participants-1.
std::pair<std::uint32_t, std::uint32_t> DomainPortSpan(std::uint32_t domain,
                                                       std::uint32_t max_participants,
                                                       const DomainPortMapping& mapping = {});

// Linux's ephemeral port range (/proc/sys/net/ipv4/ip_local_port_range); its default
// 32768-60999 when the file cannot be read.
std::pair<std::uint32_t, std::uint32_t> EphemeralPortRange();

// The domains 1..max_domain whose whole port span (max_participants participants) lies outside
// `ephemeral` and below 65536, in increasing order; `excluded` left out.
std::vector<std::uint32_t> DomainsOutsideEphemeralRange(
    std::uint32_t max_domain, std::uint32_t max_participants,
    std::pair<std::uint32_t, std::uint32_t> ephemeral, const std::vector<std::uint32_t>& excluded);

// Whether a UDP socket can bind 0.0.0.0:port now. shared = true sets SO_REUSEADDR first, as
// Fast DDS does for its discovery receivers: it then fails only when a socket that did not set
// it holds the port (the fault above). shared = false fails when any socket holds it, a running
// participant of that domain included (the domain is in use).
bool UdpPortBindable(std::uint32_t port, bool shared);

// nullopt when a participant of `domain` can open its discovery receiver; otherwise the reason,
// naming the port and what to do. Waits up to `patience_ms` for a transient holder to let go.
std::optional<std::string> DiscoveryPortProblem(std::uint32_t domain,
                                                const DomainPortMapping& mapping, int patience_ms);

}  // namespace fleetmap::dds
