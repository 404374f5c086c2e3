#include "shared/dds/domain_ports.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

namespace fleetmap::dds {

std::uint32_t DiscoveryPort(std::uint32_t domain, const DomainPortMapping& mapping) {
  return mapping.port_base + mapping.domain_gain * domain + mapping.offset_multicast_discovery;
}

std::pair<std::uint32_t, std::uint32_t> DomainPortSpan(std::uint32_t domain,
                                                       std::uint32_t max_participants,
                                                       const DomainPortMapping& mapping) {
  const std::uint32_t first = DiscoveryPort(domain, mapping);
  const std::uint32_t last = mapping.port_base + mapping.domain_gain * domain +
                             mapping.offset_unicast_user +
                             mapping.participant_gain * (std::max(max_participants, 1u) - 1);
  return {first, last};
}

std::pair<std::uint32_t, std::uint32_t> EphemeralPortRange() {
  std::ifstream file("/proc/sys/net/ipv4/ip_local_port_range");
  std::uint32_t low = 0;
  std::uint32_t high = 0;
  if (file >> low >> high && low <= high) return {low, high};
  return {32768, 60999};
}

std::vector<std::uint32_t> DomainsOutsideEphemeralRange(
    std::uint32_t max_domain, std::uint32_t max_participants,
    std::pair<std::uint32_t, std::uint32_t> ephemeral, const std::vector<std::uint32_t>& excluded) {
  std::vector<std::uint32_t> domains;
  for (std::uint32_t d = 1; d <= max_domain; ++d) {
    const auto [first, last] = DomainPortSpan(d, max_participants);
    const bool overlaps = first <= ephemeral.second && last >= ephemeral.first;
    const bool is_excluded = std::find(excluded.begin(), excluded.end(), d) != excluded.end();
    if (!overlaps && last <= 65535 && !is_excluded) domains.push_back(d);
  }
  return domains;
}

bool UdpPortBindable(std::uint32_t port, bool shared) {
  if (port == 0 || port > 65535) return false;
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const int one = 1;
  if (shared) (void)setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool bound = bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  close(fd);
  return bound;
}

std::optional<std::string> DiscoveryPortProblem(std::uint32_t domain,
                                                const DomainPortMapping& mapping, int patience_ms) {
  const std::uint32_t port = DiscoveryPort(domain, mapping);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(patience_ms);
  while (!UdpPortBindable(port, true)) {
    if (std::chrono::steady_clock::now() >= deadline) {
      const auto [low, high] = EphemeralPortRange();
      return "DDS domain " + std::to_string(domain) + ": UDP port " + std::to_string(port) +
             " (its discovery port, " + std::to_string(mapping.port_base) + " + " +
             std::to_string(mapping.domain_gain) +
             " x domain) is held by a socket that does not "
             "share it, so this participant would never discover the others; see which process "
             "holds it with `ss -uanp 'sport = :" +
             std::to_string(port) + "'`, or use another domain (Linux hands out ports " +
             std::to_string(low) + "-" + std::to_string(high) +
             " to any process: domains whose ports lie outside that range "
             "avoid this)";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

}  // namespace fleetmap::dds
