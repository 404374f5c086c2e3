// dds/network_interfaces.hpp: the fingerprint lists the loopback interface every Linux host has,
// sorted and in the documented form, and is stable between two reads.
#include "shared/dds/network_interfaces.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fleetmap::dds {
namespace {

TEST(NetworkInterfacesTest, FingerprintListsLoopbackSortedAndStable) {
  const std::string fingerprint = NetworkInterfaceFingerprint();
  EXPECT_NE(fingerprint.find("lo 127.0.0.1"), std::string::npos) << fingerprint;
  std::vector<std::string> entries;
  std::size_t start = 0;
  for (std::size_t end; (end = fingerprint.find("; ", start)) != std::string::npos; start = end + 2)
    entries.push_back(fingerprint.substr(start, end - start));
  entries.push_back(fingerprint.substr(start));
  for (std::size_t i = 1; i < entries.size(); ++i) EXPECT_LT(entries[i - 1], entries[i]);
  for (const std::string& e : entries) EXPECT_NE(e.find(' '), std::string::npos) << e;
  EXPECT_EQ(NetworkInterfaceFingerprint(), fingerprint);
}

}  // namespace
}  // namespace fleetmap::dds
