#include "shared/dds/network_interfaces.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>
#include <vector>

namespace fleetmap::dds {

std::string NetworkInterfaceFingerprint() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return {};
  std::vector<std::string> entries;
  for (const ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    if ((i->ifa_flags & IFF_UP) == 0 || (i->ifa_flags & IFF_RUNNING) == 0) continue;
    char address[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, address, sizeof(address)) == nullptr) continue;
    entries.push_back(std::string(i->ifa_name) + " " + address);
  }
  freeifaddrs(list);
  std::sort(entries.begin(), entries.end());
  std::string fingerprint;
  for (const std::string& e : entries) fingerprint += (fingerprint.empty() ? "" : "; ") + e;
  return fingerprint;
}

}  // namespace fleetmap::dds
