#pragma once
// The host's IPv4 interfaces as a participant sees them when it is created. Fast DDS 2.9 lists
// the interfaces once, at DomainParticipant creation, and never again: a participant created while
// a link was down keeps listening and announcing without it after the link is back (seen in
// tests/system/netns_fleet_test.sh, problem 6 of docs/benchmark.md). Comparing this fingerprint
// with the one taken at creation tells a node when a new participant would see other interfaces.
#include <string>

namespace fleetmap::dds {

// "name address" of every IPv4 interface that is up and running, sorted, joined by "; ";
// empty when the interfaces cannot be listed.
std::string NetworkInterfaceFingerprint();

}  // namespace fleetmap::dds
